<!-- conformance: ticks=5 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><TestAction running_ticks="1" result="SUCCESS"/><TestAction running_ticks="1" result="FAILURE"/><AlwaysSuccess/></Sequence>
  </BehaviorTree>
</root>
