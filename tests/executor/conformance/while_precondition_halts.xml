<!-- conformance: ticks=4 set@1:a=true set@2:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><TestAction running_ticks="3" result="SUCCESS" _while="a"/><AlwaysSuccess/></Sequence>
  </BehaviorTree>
</root>
