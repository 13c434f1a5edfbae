<!-- conformance: ticks=5 set@1:a=true set@3:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <WhileDoElse><ScriptCondition code="a"/><TestAction running_ticks="3" result="SUCCESS"/><TestAction running_ticks="1" result="SUCCESS"/></WhileDoElse>
  </BehaviorTree>
</root>
