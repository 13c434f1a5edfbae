<!-- conformance: ticks=3 set@1:a=1 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Decorator ID="BlackboardCheckInt" value_A="{a}" value_B="2" return_on_mismatch="SUCCESS"><Action ID="AlwaysSuccess"/></Decorator><Action ID="TestAction" running_ticks="1" result="SUCCESS"/></Sequence>
  </BehaviorTree>
</root>
