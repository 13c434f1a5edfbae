<!-- conformance: ticks=2 set@1:k=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback><ScriptCondition code="k &gt; 3"/><AlwaysSuccess/></Fallback>
  </BehaviorTree>
</root>
