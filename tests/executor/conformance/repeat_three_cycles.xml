<!-- conformance: ticks=4 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="3"><AlwaysSuccess/></Repeat>
  </BehaviorTree>
</root>
