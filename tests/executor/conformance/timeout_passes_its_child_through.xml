<!-- conformance: ticks=4 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Timeout msec="600000"><TestAction running_ticks="2" result="SUCCESS"/></Timeout><AlwaysSuccess/></Sequence>
  </BehaviorTree>
</root>
