<!-- conformance: ticks=7 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful num_attempts="3"><Action ID="TestAction" running_ticks="1" result="FAILURE"/></RetryUntilSuccessful>
  </BehaviorTree>
</root>
