<?xml version="1.0"?>
<!-- One step of shape sorting (select, servo, grasp, insert): the evaluation tests' tree, short so
     that an episode takes a few seconds. `distance` is what their variants set. -->
<root BTCPP_format="4" main_tree_to_execute="OneBlock">
  <BehaviorTree ID="OneBlock">
    <Sequence>
      <GoHome/>
      <SelectDemo distance="{distance}" part="grasp" demo="{demo}"/>
      <ServoToFrame name="servo_grasp" demo="{demo}" part="grasp"/>
      <Grasp/>
      <Insert demo="{demo}"/>
    </Sequence>
  </BehaviorTree>
</root>
