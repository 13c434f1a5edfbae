<!-- conformance: ticks=4 set@3:x=1 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <WaitValueUpdate entry="x"><AlwaysSuccess/></WaitValueUpdate>
  </BehaviorTree>
</root>
