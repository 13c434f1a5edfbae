<!-- conformance: ticks=4 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Action ID="TestAction" running_ticks="1" result="SUCCESS"/><Action ID="AlwaysSuccess"/><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></Sequence>
  </BehaviorTree>
</root>
