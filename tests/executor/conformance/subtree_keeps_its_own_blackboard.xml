<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="x := 0"/><SubTree ID="Sub"/><ScriptCondition code="x == 0"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Script code="x := 3"/>
  </BehaviorTree>
</root>
