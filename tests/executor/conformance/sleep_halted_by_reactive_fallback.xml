<!-- conformance: ticks=4 set@1:done=false set@3:done=true -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback><ScriptCondition code="done"/><Sleep msec="600000"/></ReactiveFallback>
  </BehaviorTree>
</root>
