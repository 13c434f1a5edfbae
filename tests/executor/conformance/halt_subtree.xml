<!-- conformance: ticks=3 set@1:a=false set@2:a=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback><ScriptCondition code="a"/><SubTree ID="Sub"/></ReactiveFallback>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence><AlwaysSuccess/><TestAction running_ticks="5" result="SUCCESS"/></Sequence>
  </BehaviorTree>
</root>
