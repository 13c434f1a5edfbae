<!-- conformance: ticks=2 set@1:a=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="Sub" in="{a}" out="{b}"/><ScriptCondition code="b == 7"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence><ScriptCondition code="in"/><Script code="out := 7"/></Sequence>
  </BehaviorTree>
</root>
