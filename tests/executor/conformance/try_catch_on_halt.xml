<!-- conformance: ticks=4 set@1:a=true set@2:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><TryCatch catch_on_halt="true"><TestAction running_ticks="3" result="SUCCESS"/><Script code="caught := true"/></TryCatch></ReactiveSequence>
  </BehaviorTree>
</root>
