<?xml version="1.0"?>
<!--
  The shape of the sorting job, with the robot left out: for each of three blocks, try to
  "place" it (a scripted stand-in that fails the first attempt on the triangle), retry,
  and keep a tally. It exercises what the real job uses: a SubTree per block with port
  remapping, RetryUntilSuccessful, scripts and pre/post conditions.
  Run it with: servotree run trees/examples/sorting_plan.xml (add the print-blackboard option
  to see the tally).
-->
<root BTCPP_format="4" main_tree_to_execute="SortBlocks">

  <BehaviorTree ID="SortBlocks">
    <Sequence name="sort">
      <Script code="placed := 0; attempts := 0; order := ''"/>
      <SubTree ID="PlaceBlock" name="square"   block="square" placed="{placed}" attempts="{attempts}" order="{order}"/>
      <SubTree ID="PlaceBlock" name="triangle" block="triangle" placed="{placed}" attempts="{attempts}" order="{order}"/>
      <SubTree ID="PlaceBlock" name="circle"   block="circle" placed="{placed}" attempts="{attempts}" order="{order}"/>
      <ScriptCondition name="all_placed" code="placed == 3"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="PlaceBlock">
    <Sequence>
      <Script code="missed := false"/>
      <RetryUntilSuccessful num_attempts="3">
        <Sequence>
          <Script code="attempts += 1"/>
          <!-- the stand-in for a failed insertion: the triangle's first try misses -->
          <AlwaysFailure _skipIf="block != 'triangle' || missed" _post="missed := true"/>
          <Script code="placed += 1; order := order .. block .. ';'"/>
        </Sequence>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="PlaceBlock">
      <input_port name="block">name of the block to place</input_port>
      <inout_port name="placed">blocks placed so far</inout_port>
      <inout_port name="attempts">placing attempts so far</inout_port>
      <inout_port name="order">blocks in the order they were placed</inout_port>
    </SubTree>
  </TreeNodesModel>
</root>
