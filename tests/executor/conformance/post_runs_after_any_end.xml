<!-- conformance: ticks=3 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><TestAction running_ticks="1" result="SUCCESS" _post="n := 5"/><ScriptCondition code="n == 5"/></Sequence>
  </BehaviorTree>
</root>
