<!-- conformance: ticks=2 set@1:go=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Precondition if="go" else="SKIPPED"><TestAction running_ticks="1" result="SUCCESS"/></Precondition><AlwaysSuccess/></Sequence>
  </BehaviorTree>
</root>
