<!-- conformance: ticks=2 -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="a := 5"/><ScriptCondition code="a &gt; 2 &amp;&amp; a &lt;= 5 &amp;&amp; !(a == 4)"/></Sequence>
  </BehaviorTree>
</root>
