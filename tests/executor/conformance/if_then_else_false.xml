<!-- conformance: ticks=3 set@1:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <IfThenElse><ScriptCondition code="a"/><TestAction running_ticks="1" result="SUCCESS"/><TestAction running_ticks="1" result="FAILURE"/></IfThenElse>
  </BehaviorTree>
</root>
