<!-- conformance: ticks=2 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Action ID="SetBlackboard" value="3" output_key="n"/><Decorator ID="BlackboardCheckInt" value_A="{n}" value_B="3" return_on_mismatch="FAILURE"><Action ID="AlwaysSuccess"/></Decorator></Sequence>
  </BehaviorTree>
</root>
