<?xml version="1.0"?>
<!--
  Shape sorting, FlowControl-C (conditional servoing): for each step, compare the wrist view
  with the first frame of every demonstration of every block, pick the best one (blackboard
  entry `distance`: robust by default, reprojection, point_quality, colour_quality, learned, random),
  servo its grasp part, grasp, servo its insert part, release, and go back to the home pose;
  repeat while the wrist depth shows a block-sized object on the table (ObjectsOnTable).
  A step that fails (a servo that gives up, a goal the arm refuses, a block that slips out of
  the fingers) is tried again up to `attempts` times in all (default 3): Recover opens the
  fingers, lifts clear and goes back to the observation pose, and the step starts again from a
  fresh selection that leaves out every demonstration that already failed in this step.
  Run it on the simulated Panda (the default demonstration pool is recorded once):
    servotree run trees/shape_sorting.xml --sim shape_sorting --seed 1000
    servotree run trees/shape_sorting.xml --sim shape_sorting --seed 1000 --set distance=point_quality
  One step is the SubTree SortOneBlock, tried again by SortOneBlockReselecting: change them to
  change what a step does.
-->
<root BTCPP_format="4" main_tree_to_execute="ShapeSorting">

  <BehaviorTree ID="ShapeSorting">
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
    <Sequence>
      <Script code="failed_demos := ''"/>
      <RetryUntilSuccessful num_attempts="{attempts}">
        <Fallback>
          <Sequence name="one_attempt">
            <Script name="nothing_selected_yet" code="demo := ''"/>
            <SubTree ID="SortOneBlock" distance="{distance}" weights="{weights}" sorted="{sorted}"
                     exclude="{failed_demos}" demo="{demo}"/>
          </Sequence>
          <Sequence name="recover_then_select_again">
            <Script name="leave_out_the_failed_demo" code="failed_demos := failed_demos .. demo .. ';'"/>
            <Recover demo="{recovered_demo}" object="{recovered_object}" score="{recovered_score}"/>
            <AlwaysFailure/>
          </Sequence>
        </Fallback>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="SortOneBlock">
    <Sequence>
      <SelectDemo distance="{distance}" weights="{weights}" part="grasp" exclude="{exclude}"
                  demo="{demo}" object="{object}" score="{score}"/>
      <ServoToFrame name="servo_grasp" demo="{demo}" part="grasp"/>
      <Grasp/>
      <Insert demo="{demo}"/>
      <GoHome/>
      <Script code="sorted += 1"/>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="SortOneBlockReselecting">
      <input_port name="distance" default="robust">selection distance of SelectDemo</input_port>
      <input_port name="weights" default="">weight file of the learned distance; empty: the shipped one</input_port>
      <input_port name="attempts" default="3">attempts of one step, the first included</input_port>
      <inout_port name="sorted">blocks sorted so far</inout_port>
    </SubTree>
    <SubTree ID="SortOneBlock">
      <input_port name="distance" default="robust">selection distance of SelectDemo</input_port>
      <input_port name="weights" default="">weight file of the learned distance; empty: the shipped one</input_port>
      <input_port name="exclude" default="">';'-separated demos SelectDemo leaves out</input_port>
      <output_port name="demo">the selected demonstration</output_port>
      <inout_port name="sorted">blocks sorted so far</inout_port>
    </SubTree>
  </TreeNodesModel>
</root>
