<!-- conformance: ticks=3 set@1:a=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <IfThenElse><ScriptCondition code="a"/><TestAction running_ticks="1" result="SUCCESS"/><AlwaysFailure/></IfThenElse>
  </BehaviorTree>
</root>
