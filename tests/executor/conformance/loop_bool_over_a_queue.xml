<!-- conformance: ticks=3 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <LoopBool queue="true;false" value="{b}"><ScriptCondition code="b"/></LoopBool>
  </BehaviorTree>
</root>
