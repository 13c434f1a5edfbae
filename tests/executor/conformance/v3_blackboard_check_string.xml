<!-- conformance: ticks=3 set@1:s=go -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Decorator ID="BlackboardCheckString" value_A="{s}" value_B="go" return_on_mismatch="FAILURE"><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></Decorator>
  </BehaviorTree>
</root>
