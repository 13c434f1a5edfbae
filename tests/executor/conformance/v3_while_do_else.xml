<!-- conformance: ticks=5 set@1:a=1 set@3:a=0 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <WhileDoElse><Decorator ID="BlackboardCheckInt" value_A="{a}" value_B="1" return_on_mismatch="FAILURE"><Action ID="AlwaysSuccess"/></Decorator><Action ID="TestAction" running_ticks="3" result="SUCCESS"/><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></WhileDoElse>
  </BehaviorTree>
</root>
