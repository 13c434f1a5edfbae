<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="a:=1; b:=a+2*3"/>
      <ScriptCondition code="b == 7"/>
      <SubTree ID="Sub" x="{b}" y="5"/>
      <RetryUntilSuccessful num_attempts="3">
        <AlwaysFailure/>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence>
      <ScriptCondition code="x == 7 &amp;&amp; y == 5"/>
      <Script code="x := x + 1"/>
    </Sequence>
  </BehaviorTree>
</root>
