<!-- conformance: ticks=5 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <AsyncFallback><AlwaysFailure/><AlwaysFailure/><AlwaysSuccess/></AsyncFallback>
  </BehaviorTree>
</root>
