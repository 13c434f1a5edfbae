<!-- conformance: ticks=7 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SequenceWithMemory><AlwaysSuccess/><TestAction running_ticks="1" result="SUCCESS"/><TestAction running_ticks="1" result="FAILURE"/><AlwaysSuccess/></SequenceWithMemory>
  </BehaviorTree>
</root>
