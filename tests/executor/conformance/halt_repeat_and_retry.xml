<!-- conformance: ticks=3 set@1:a=true set@2:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><Repeat num_cycles="3"><RetryUntilSuccessful num_attempts="2"><TestAction running_ticks="4" result="SUCCESS"/></RetryUntilSuccessful></Repeat></ReactiveSequence>
  </BehaviorTree>
</root>
