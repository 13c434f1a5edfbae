<!-- conformance: ticks=4 set@1:a=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><AlwaysSuccess/><TestAction running_ticks="2" result="SUCCESS"/></ReactiveSequence>
  </BehaviorTree>
</root>
