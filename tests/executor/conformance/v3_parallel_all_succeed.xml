<!-- conformance: ticks=4 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_threshold="2" failure_threshold="1"><Action ID="TestAction" running_ticks="1" result="SUCCESS"/><Action ID="TestAction" running_ticks="2" result="SUCCESS"/></Parallel>
  </BehaviorTree>
</root>
