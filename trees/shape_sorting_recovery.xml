<?xml version="1.0"?>
<!--
  Shape sorting with conditional re-selection after a failure (the paper's recovery
  experiment): a step that fails (the block slipped out of the fingers while carrying, which
  Insert sees in the measured gripper width, or a servo that gave up) is followed by Recover
  (open, lift clear, back to the observation pose, search the table for the block if it is not
  in view) and the step starts again from demo selection, so the demonstration that fits the
  block where it now lies is chosen. Up to three attempts per step.
  Run it with forced drops during the carry:
    servotree run trees/shape_sorting_recovery.xml --sim shape_sorting --seed 1000 --fault drop:p=0.25
  Compare with the retrack baseline, trees/shape_sorting_retrack.xml.
-->
<root BTCPP_format="4" main_tree_to_execute="ShapeSortingRecovery">
  <include path="shape_sorting.xml"/>

  <BehaviorTree ID="ShapeSortingRecovery">
    <Sequence>
      <Script code="steps := 0; sorted := 0; step_failed := false"/>
      <GoHome/>
      <Inverter name="until_no_block_is_left">
        <KeepRunningUntilFailure>
          <Sequence>
            <ScriptCondition name="steps_left" code="steps &lt; 6"/>
            <ObjectsOnTable name="a_block_is_left"/>
            <Script code="steps += 1"/>
            <Fallback>
              <SubTree ID="SortOneBlockReselecting" distance="{distance}" weights="{weights}" sorted="{sorted}"/>
              <Script name="note_the_failure" code="step_failed := true"/>
            </Fallback>
            <ScriptCondition name="step_succeeded" code="!step_failed"/>
          </Sequence>
        </KeepRunningUntilFailure>
      </Inverter>
      <ScriptCondition name="every_step_succeeded" code="!step_failed &amp;&amp; sorted &gt; 0"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="SortOneBlockReselecting">
    <RetryUntilSuccessful num_attempts="3">
      <Fallback>
        <SubTree ID="SortOneBlock" distance="{distance}" weights="{weights}" sorted="{sorted}"/>
        <Sequence name="recover_then_select_again">
          <Recover demo="{recovered_demo}" object="{recovered_object}" score="{recovered_score}"/>
          <AlwaysFailure/>
        </Sequence>
      </Fallback>
    </RetryUntilSuccessful>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="SortOneBlockReselecting">
      <input_port name="distance" default="robust">selection distance of SelectDemo</input_port>
      <input_port name="weights" default="">weight file of the learned distance; empty: the shipped one</input_port>
      <inout_port name="sorted">blocks sorted so far</inout_port>
    </SubTree>
  </TreeNodesModel>
</root>
