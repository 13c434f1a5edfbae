<!-- conformance: ticks=3 set@1:d=x -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Decorator ID="BlackboardCheckDouble" value_A="{d}" value_B="1.5" return_on_mismatch="FAILURE"><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></Decorator>
  </BehaviorTree>
</root>
