<?xml version="1.0"?>
<!--
  The paper's recovery baseline: as the shipped shape_sorting.xml, but after a failed step the
  robot recovers and then retracks the demonstration it was following, from its start, instead
  of selecting again. When the block dropped somewhere else than where it was picked, that
  demonstration no longer fits, which is what conditional re-selection fixes.
  Run it:  servotree run trees/shape_sorting_retrack.xml --sim shape_sorting --seed 1000 --fault drop:p=0.25
-->
<root BTCPP_format="4" main_tree_to_execute="ShapeSortingRetrack">
  <include path="shape_sorting.xml"/>

  <BehaviorTree ID="ShapeSortingRetrack">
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
              <SubTree ID="SortOneBlockRetracking" distance="{distance}" weights="{weights}" sorted="{sorted}"/>
              <Script name="note_the_failure" code="step_failed := true"/>
            </Fallback>
            <ScriptCondition name="step_succeeded" code="!step_failed"/>
          </Sequence>
        </KeepRunningUntilFailure>
      </Inverter>
      <ScriptCondition name="every_step_succeeded" code="!step_failed &amp;&amp; sorted &gt; 0"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="SortOneBlockRetracking">
    <Sequence>
      <SelectDemo distance="{distance}" weights="{weights}" part="grasp" demo="{demo}" object="{object}" score="{score}"/>
      <RetryUntilSuccessful num_attempts="3">
        <Fallback>
          <Sequence name="follow_the_demo">
            <ServoToFrame name="servo_grasp" demo="{demo}" part="grasp"/>
            <Grasp/>
            <Insert demo="{demo}"/>
            <GoHome/>
            <Script code="sorted += 1"/>
          </Sequence>
          <Sequence name="recover_then_retrack">
            <Recover demo="{recovered_demo}" object="{recovered_object}" score="{recovered_score}"/>
            <GoHome/>
            <AlwaysFailure/>
          </Sequence>
        </Fallback>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="SortOneBlockRetracking">
      <input_port name="distance" default="robust">selection distance of SelectDemo</input_port>
      <input_port name="weights" default="">weight file of the learned distance; empty: the shipped one</input_port>
      <inout_port name="sorted">blocks sorted so far</inout_port>
    </SubTree>
  </TreeNodesModel>
</root>
