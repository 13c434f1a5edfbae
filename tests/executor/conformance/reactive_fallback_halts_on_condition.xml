<!-- conformance: ticks=5 set@1:a=false set@3:a=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback><ScriptCondition code="a"/><TestAction running_ticks="3" result="FAILURE"/></ReactiveFallback>
  </BehaviorTree>
</root>
