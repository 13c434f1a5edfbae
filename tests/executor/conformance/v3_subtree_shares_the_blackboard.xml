<!-- conformance: ticks=2 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="Sub" __shared_blackboard="true"/><Decorator ID="BlackboardCheckInt" value_A="{n}" value_B="7" return_on_mismatch="FAILURE"><Action ID="AlwaysSuccess"/></Decorator></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Action ID="SetBlackboard" value="7" output_key="n"/>
  </BehaviorTree>
</root>
