<!-- conformance: ticks=6 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <AsyncSequence><AlwaysSuccess/><AlwaysSuccess/><TestAction running_ticks="1" result="SUCCESS"/></AsyncSequence>
  </BehaviorTree>
</root>
