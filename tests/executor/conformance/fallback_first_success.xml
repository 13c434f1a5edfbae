<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><AlwaysFailure/><AlwaysSuccess/><AlwaysFailure/></Fallback>
  </BehaviorTree>
</root>
