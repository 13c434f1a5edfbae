<!-- conformance: ticks=3 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="3"><Sequence><TestAction running_ticks="1" result="SUCCESS"/><AlwaysFailure/></Sequence></Repeat>
  </BehaviorTree>
</root>
