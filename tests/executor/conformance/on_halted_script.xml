<!-- conformance: ticks=4 set@1:stop=false set@1:h=false set@2:stop=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><ReactiveFallback><ScriptCondition code="stop"/><TestAction running_ticks="3" result="SUCCESS" _onHalted="h := true"/></ReactiveFallback><ScriptCondition code="h"/></Sequence>
  </BehaviorTree>
</root>
