<!-- conformance: ticks=5 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><Action ID="TestAction" running_ticks="1" result="FAILURE"/><Action ID="AlwaysFailure"/><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></Fallback>
  </BehaviorTree>
</root>
