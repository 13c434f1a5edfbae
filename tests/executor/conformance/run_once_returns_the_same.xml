<!-- conformance: ticks=5 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="2"><Sequence><RunOnce then_skip="false"><AlwaysSuccess/></RunOnce><TestAction running_ticks="1" result="SUCCESS"/></Sequence></Repeat>
  </BehaviorTree>
</root>
