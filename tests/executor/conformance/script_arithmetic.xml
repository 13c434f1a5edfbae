<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="a := 3; b := a * 2 + 1"/><ScriptCondition code="b == 7"/></Sequence>
  </BehaviorTree>
</root>
