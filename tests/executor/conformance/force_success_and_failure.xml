<!-- conformance: ticks=3 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><ForceFailure><TestAction running_ticks="1" result="SUCCESS"/></ForceFailure><ForceSuccess><AlwaysFailure/></ForceSuccess></Fallback>
  </BehaviorTree>
</root>
