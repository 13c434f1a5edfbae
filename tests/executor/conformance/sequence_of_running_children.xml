<!-- conformance: ticks=6 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><TestAction running_ticks="2" result="SUCCESS"/><TestAction running_ticks="1" result="SUCCESS"/></Sequence>
  </BehaviorTree>
</root>
