<!-- conformance: ticks=4 set@3:x=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><WasEntryUpdated entry="x"/><TestAction running_ticks="1" result="SUCCESS"/></Fallback>
  </BehaviorTree>
</root>
