<!-- conformance: ticks=5 set@1:a=true set@4:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><Sequence><Timeout msec="600000"><TestAction running_ticks="5" result="SUCCESS"/></Timeout><AlwaysSuccess/></Sequence></ReactiveSequence>
  </BehaviorTree>
</root>
