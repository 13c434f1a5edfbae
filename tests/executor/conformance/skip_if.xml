<!-- conformance: ticks=2 set@1:s=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><AlwaysFailure _skipIf="s"/><AlwaysSuccess/></Sequence>
  </BehaviorTree>
</root>
