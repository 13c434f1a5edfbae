<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="Sub" _autoremap="true"/><ScriptCondition code="x == 3"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Script code="x := 3"/>
  </BehaviorTree>
</root>
