<!-- conformance: ticks=3 set@1:a=true set@2:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><IfThenElse><AlwaysSuccess/><TestAction running_ticks="5" result="SUCCESS"/><AlwaysFailure/></IfThenElse></ReactiveSequence>
  </BehaviorTree>
</root>
