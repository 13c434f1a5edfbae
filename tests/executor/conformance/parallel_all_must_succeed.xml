<!-- conformance: ticks=5 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_count="-1"><TestAction running_ticks="1" result="SUCCESS"/><TestAction running_ticks="2" result="SUCCESS"/></Parallel>
  </BehaviorTree>
</root>
