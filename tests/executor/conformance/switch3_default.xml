<!-- conformance: ticks=3 set@1:v=z -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Switch3 variable="{v}" case_1="x" case_2="y" case_3="w"><AlwaysFailure/><AlwaysFailure/><AlwaysFailure/><TestAction running_ticks="1" result="SUCCESS"/></Switch3>
  </BehaviorTree>
</root>
