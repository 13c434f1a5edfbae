<!-- conformance: ticks=3 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Inverter><Action ID="AlwaysFailure"/></Inverter><ForceSuccess><Action ID="TestAction" running_ticks="1" result="FAILURE"/></ForceSuccess><ForceFailure><Action ID="AlwaysSuccess"/></ForceFailure></Sequence>
  </BehaviorTree>
</root>
