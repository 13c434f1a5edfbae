<!-- conformance: ticks=4 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful num_attempts="3"><AlwaysFailure/></RetryUntilSuccessful>
  </BehaviorTree>
</root>
