<!-- conformance: ticks=3 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SkipUnlessUpdated entry="x"><AlwaysFailure/></SkipUnlessUpdated><AlwaysSuccess/></Sequence>
  </BehaviorTree>
</root>
