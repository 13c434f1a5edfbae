<!-- conformance: ticks=4 set@1:a=true set@3:a=false -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><ScriptCondition code="a"/><Delay delay_msec="600000"><AlwaysSuccess/></Delay></ReactiveSequence>
  </BehaviorTree>
</root>
