<!-- conformance: ticks=2 set@1:f=true set@1:t=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><AlwaysSuccess _failureIf="f"/><AlwaysFailure _successIf="t"/></Fallback>
  </BehaviorTree>
</root>
