<!-- conformance: ticks=4 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="Sub"/><AlwaysSuccess/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence><TestAction running_ticks="1" result="SUCCESS"/><TestAction running_ticks="1" result="SUCCESS"/></Sequence>
  </BehaviorTree>
</root>
