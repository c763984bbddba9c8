<?xml version="1.0"?>
<!--
  The FlowControl baseline: the shape-sorting job of shape_sorting.xml with a uniformly random
  demonstration for each step (among all demonstrations of all blocks) instead of the one that
  best matches the view. The paper's reference point for what conditional selection adds.
  Run it:  servotree run trees/flowcontrol.xml --sim shape_sorting --seed 1000
  The draws follow the episode seed (--seed), so the same seed gives the same choices.
-->
<root BTCPP_format="4" main_tree_to_execute="FlowControl">
  <include path="shape_sorting.xml"/>

  <BehaviorTree ID="FlowControl">
    <Sequence>
      <Script code="distance := 'random'"/>
      <SubTree ID="ShapeSorting" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
</root>
