<!-- conformance: ticks=3 set@1:v=y -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Switch2 variable="{v}" case_1="x" case_2="y"><Action ID="AlwaysFailure"/><Action ID="TestAction" running_ticks="1" result="SUCCESS"/><Action ID="AlwaysFailure"/></Switch2>
  </BehaviorTree>
</root>
