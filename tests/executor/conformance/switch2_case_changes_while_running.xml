<!-- conformance: ticks=5 set@1:v=x set@3:v=y -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Switch2 variable="{v}" case_1="x" case_2="y"><TestAction running_ticks="3" result="SUCCESS"/><TestAction running_ticks="3" result="FAILURE"/><AlwaysFailure/></Switch2>
  </BehaviorTree>
</root>
