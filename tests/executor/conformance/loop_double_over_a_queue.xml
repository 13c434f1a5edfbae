<!-- conformance: ticks=4 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="sum := 0.0"/><LoopDouble queue="0.5;1.5" value="{d}"><Script code="sum := sum + d"/></LoopDouble><ScriptCondition code="sum == 2.0"/></Sequence>
  </BehaviorTree>
</root>
