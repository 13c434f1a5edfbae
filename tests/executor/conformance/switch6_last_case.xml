<!-- conformance: ticks=3 set@1:v=f -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Switch6 variable="{v}" case_1="a" case_2="b" case_3="c" case_4="d" case_5="e" case_6="f"><AlwaysFailure/><AlwaysFailure/><AlwaysFailure/><AlwaysFailure/><AlwaysFailure/><TestAction running_ticks="1" result="SUCCESS"/><AlwaysFailure/></Switch6>
  </BehaviorTree>
</root>
