<!-- conformance: ticks=3 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Inverter><AlwaysFailure/></Inverter><Inverter><TestAction running_ticks="1" result="SUCCESS"/></Inverter></Sequence>
  </BehaviorTree>
</root>
