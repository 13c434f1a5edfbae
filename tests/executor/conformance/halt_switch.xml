<!-- conformance: ticks=3 set@1:a=true set@1:v=x set@2:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><Switch2 variable="{v}" case_1="x" case_2="y"><TestAction running_ticks="5" result="SUCCESS"/><AlwaysFailure/><AlwaysFailure/></Switch2></ReactiveSequence>
  </BehaviorTree>
</root>
