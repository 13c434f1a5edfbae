<!-- conformance: ticks=5 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="2"><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></Repeat>
  </BehaviorTree>
</root>
