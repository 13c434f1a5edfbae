<!-- conformance: ticks=3 set@1:a=0 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <IfThenElse><Decorator ID="BlackboardCheckInt" value_A="{a}" value_B="1" return_on_mismatch="FAILURE"><Action ID="AlwaysSuccess"/></Decorator><Action ID="TestAction" running_ticks="1" result="SUCCESS"/><Action ID="TestAction" running_ticks="1" result="FAILURE"/></IfThenElse>
  </BehaviorTree>
</root>
