<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="x := 1"/><UnsetBlackboard key="x"/><WasEntryUpdated entry="x"/></Sequence>
  </BehaviorTree>
</root>
