<!-- conformance: ticks=2 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Action ID="AlwaysSuccess"/><Action ID="AlwaysFailure"/><Action ID="AlwaysSuccess"/></Sequence>
  </BehaviorTree>
</root>
