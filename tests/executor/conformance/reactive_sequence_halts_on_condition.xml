<!-- conformance: ticks=5 set@1:a=true set@3:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><TestAction running_ticks="3" result="SUCCESS"/></ReactiveSequence>
  </BehaviorTree>
</root>
