<!-- conformance: ticks=3 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><TryCatch><AlwaysSuccess/><AlwaysFailure/><Script code="caught := true"/></TryCatch><ScriptCondition code="caught"/></Sequence>
  </BehaviorTree>
</root>
