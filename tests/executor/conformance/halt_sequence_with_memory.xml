<!-- conformance: ticks=6 set@1:a=true set@3:a=false set@4:a=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><SequenceWithMemory><TestAction running_ticks="1" result="SUCCESS"/><TestAction running_ticks="5" result="SUCCESS"/></SequenceWithMemory></ReactiveSequence>
  </BehaviorTree>
</root>
