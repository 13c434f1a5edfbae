<!-- conformance: ticks=4 set@1:v=b set@2:v=e -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Switch5 variable="{v}" case_1="a" case_2="b" case_3="c" case_4="d" case_5="e"><AlwaysFailure/><TestAction running_ticks="3" result="SUCCESS"/><AlwaysFailure/><AlwaysFailure/><TestAction running_ticks="1" result="FAILURE"/><AlwaysSuccess/></Switch5>
  </BehaviorTree>
</root>
