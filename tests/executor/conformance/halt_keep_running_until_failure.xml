<!-- conformance: ticks=4 set@1:a=true set@4:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><KeepRunningUntilFailure><TestAction running_ticks="1" result="SUCCESS"/></KeepRunningUntilFailure></ReactiveSequence>
  </BehaviorTree>
</root>
