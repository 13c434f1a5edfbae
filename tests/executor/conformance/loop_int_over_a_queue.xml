<!-- conformance: ticks=5 set@1:sum=0 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><LoopInt queue="1;2;3" value="{v}"><Script code="sum := sum + v"/></LoopInt><ScriptCondition code="sum == 6"/></Sequence>
  </BehaviorTree>
</root>
