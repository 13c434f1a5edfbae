<!-- conformance: ticks=3 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_threshold="1" failure_threshold="1"><Action ID="TestAction" running_ticks="3" result="SUCCESS"/><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></Parallel>
  </BehaviorTree>
</root>
