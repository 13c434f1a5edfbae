<!-- conformance: ticks=3 set@1:v=y -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Switch2 variable="{v}" case_1="x" case_2="y"><AlwaysFailure/><TestAction running_ticks="1" result="SUCCESS"/><AlwaysFailure/></Switch2>
  </BehaviorTree>
</root>
