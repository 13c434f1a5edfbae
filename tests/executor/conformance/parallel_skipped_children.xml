<!-- conformance: ticks=4 set@1:skip=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_count="-1"><AlwaysSuccess _skipIf="skip"/><TestAction running_ticks="1" result="SUCCESS"/></Parallel>
  </BehaviorTree>
</root>
