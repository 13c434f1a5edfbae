<!-- conformance: ticks=4 set@1:b=true set@3:b=false -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Decorator ID="BlackboardCheckBool" value_A="{b}" value_B="true" return_on_mismatch="FAILURE"><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></Decorator>
  </BehaviorTree>
</root>
