<!-- conformance: ticks=3 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <TryCatch><AlwaysSuccess/><TestAction running_ticks="1" result="SUCCESS"/><Script code="caught := true"/></TryCatch>
  </BehaviorTree>
</root>
