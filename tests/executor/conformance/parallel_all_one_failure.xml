<!-- conformance: ticks=4 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ParallelAll max_failures="1"><TestAction running_ticks="1" result="FAILURE"/><TestAction running_ticks="2" result="SUCCESS"/></ParallelAll>
  </BehaviorTree>
</root>
