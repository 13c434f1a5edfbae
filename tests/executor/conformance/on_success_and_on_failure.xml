<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><AlwaysSuccess _onSuccess="x := 1"/><ForceSuccess><AlwaysFailure _onFailure="y := 2"/></ForceSuccess><ScriptCondition code="x == 1 &amp;&amp; y == 2"/></Sequence>
  </BehaviorTree>
</root>
