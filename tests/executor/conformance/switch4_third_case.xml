<!-- conformance: ticks=3 set@1:v=c -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Switch4 variable="{v}" case_1="a" case_2="b" case_3="c" case_4="d"><AlwaysFailure/><AlwaysFailure/><TestAction running_ticks="1" result="SUCCESS"/><AlwaysFailure/><AlwaysFailure/></Switch4>
  </BehaviorTree>
</root>
