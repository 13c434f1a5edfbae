<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="a := 2; a += 3; a *= 2"/><ScriptCondition code="a == 10"/></Sequence>
  </BehaviorTree>
</root>
