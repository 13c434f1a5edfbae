<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="s := 'hello'"/><ScriptCondition code="s == 'hello'"/></Sequence>
  </BehaviorTree>
</root>
