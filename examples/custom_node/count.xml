<?xml version="1.0"?>
<!-- Uses the example plugin: count to 4, then check that the count passed 3. -->
<root BTCPP_format="4" main_tree_to_execute="Count">
  <BehaviorTree ID="Count">
    <Sequence>
      <CountTo target="4" count="{n}"/>
      <IsAbove value="{n}" threshold="3"/>
    </Sequence>
  </BehaviorTree>
</root>
