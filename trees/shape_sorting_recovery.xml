<?xml version="1.0"?>
<!--
  Shape sorting with conditional re-selection after a failure (the paper's recovery
  experiment). The shipped sorting tree already does it: a step that fails (the block slipped
  out of the fingers while carrying, which Insert sees in the measured gripper width, or a servo
  that gave up) is followed by Recover (open, lift clear, back to the observation pose, search
  the table for the block if it is not in view) and the step starts again from demo selection,
  so the demonstration that fits the block where it now lies is chosen (SortOneBlockReselecting
  in shape_sorting.xml, three attempts per step). This file names that tree for the experiment.
  Run it with forced drops during the carry:
    servotree run trees/shape_sorting_recovery.xml --sim shape_sorting --seed 1000 --fault drop:p=0.25
  Compare with the retrack baseline, trees/shape_sorting_retrack.xml.
-->
<root BTCPP_format="4" main_tree_to_execute="ShapeSortingRecovery">
  <include path="shape_sorting.xml"/>

  <BehaviorTree ID="ShapeSortingRecovery">
    <SubTree ID="ShapeSorting" _autoremap="true"/>
  </BehaviorTree>
</root>
