<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <LoopInt queue="" if_empty="FAILURE" value="{v}"><AlwaysSuccess/></LoopInt>
  </BehaviorTree>
</root>
