<!-- conformance: ticks=3 set@1:a=1 set@2:a=0 -->
<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence><Decorator ID="BlackboardCheckInt" value_A="{a}" value_B="1" return_on_mismatch="FAILURE"><Action ID="AlwaysSuccess"/></Decorator><SubTree ID="Sub"/></ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence><Action ID="AlwaysSuccess"/><Action ID="TestAction" running_ticks="5" result="SUCCESS"/></Sequence>
  </BehaviorTree>
</root>
