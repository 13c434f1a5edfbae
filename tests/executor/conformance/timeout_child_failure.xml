<!-- conformance: ticks=3 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><Timeout msec="600000"><TestAction running_ticks="1" result="FAILURE"/></Timeout><AlwaysSuccess/></Fallback>
  </BehaviorTree>
</root>
