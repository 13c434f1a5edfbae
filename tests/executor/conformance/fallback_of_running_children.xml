<!-- conformance: ticks=5 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><TestAction running_ticks="1" result="FAILURE"/><TestAction running_ticks="2" result="SUCCESS"/></Fallback>
  </BehaviorTree>
</root>
