<!-- conformance: ticks=5 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <LoopString queue="a;b" value="{s}"><TestAction running_ticks="1" result="SUCCESS"/></LoopString>
  </BehaviorTree>
</root>
