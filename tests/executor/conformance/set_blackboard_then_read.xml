<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SetBlackboard value="42" output_key="k"/><ScriptCondition code="k == 42"/></Sequence>
  </BehaviorTree>
</root>
