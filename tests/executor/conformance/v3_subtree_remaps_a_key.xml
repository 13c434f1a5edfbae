<!-- conformance: ticks=3 set@1:a=1 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="Sub" in="a"/><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Decorator ID="BlackboardCheckInt" value_A="{in}" value_B="1" return_on_mismatch="FAILURE"><Action ID="AlwaysSuccess"/></Decorator>
  </BehaviorTree>
</root>
