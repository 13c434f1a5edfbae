<!-- conformance: ticks=5 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SequenceStar><Action ID="AlwaysSuccess"/><Action ID="TestAction" running_ticks="1" result="SUCCESS"/><Action ID="TestAction" running_ticks="1" result="FAILURE"/><Action ID="AlwaysSuccess"/></SequenceStar>
  </BehaviorTree>
</root>
