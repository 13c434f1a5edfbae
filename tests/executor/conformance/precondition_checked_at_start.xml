<!-- conformance: ticks=4 set@1:go=true set@2:go=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Precondition if="go" else="FAILURE"><TestAction running_ticks="2" result="SUCCESS"/></Precondition>
  </BehaviorTree>
</root>
