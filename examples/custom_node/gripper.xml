<?xml version="1.0"?>
<!-- Uses the example task plugin (libtask_nodes.so): is the gripper open? -->
<root BTCPP_format="4" main_tree_to_execute="GripperOpen">
  <BehaviorTree ID="GripperOpen">
    <GripperWiderThan min_mm="60" width_mm="{width_mm}"/>
  </BehaviorTree>
</root>
