<?xml version="1.0"?>
<!--
  Tower (the paper's scene permutations): three blocks stacked in an unknown order are taken off
  one at a time, top first, and each is inserted into its hole. Nothing in the tree knows the
  order: every step compares the wrist view with the first frame of every demonstration of every
  block and picks the best (blackboard entry `distance`, robust by default). The pool holds
  per-block demos, each showing one block at the level where it lay once the blocks above it were
  gone, so the block on top of the live stack finds a demo of its kind that saw it near where it
  lies (a demo of another level often fits best: the servo makes up the height).
  A step is the shape-sorting step with re-selection (SortOneBlockReselecting: select, servo the
  grasp part, grasp, insert, go home; when that fails, Recover searches the table and the step
  selects again, up to three attempts: the last block often lies where no demo saw one). The
  tree repeats it until the three blocks are sorted, while a block is seen: one standing on the
  table (ObjectsOnTable), a stack, too tall to count as one block, that some demo still matches
  (AnyDemoMatches), or, when no demo matches from the home pose, a stack that Recover finds on
  the table and looks at from above until a demo matches (look_for_the_stack). It succeeds only
  when all three were sorted: stopping at a stack nothing matches is not a finished job.
  Run it on the simulated Panda (the tower's default pool is recorded once, seeds 0-9):
    servotree run trees/tower.xml --sim tower --seed 1000
  or with a pool of your own (each demo first takes the blocks above its block off, unrecorded):
    servotree record --scene tower --seeds 0-9 --objects all -j 2 --out pools/tower
    servotree run trees/tower.xml --sim tower --seed 1000 --demos pools/tower
  Measured over the six stacking orders (seeds 1000-1119): all three blocks inserted in 119 of
  120 towers; the failure a stack no demo matched at the home pose (docs/tower.md).
-->
<root BTCPP_format="4" main_tree_to_execute="Tower">
  <include path="shape_sorting.xml"/>

  <BehaviorTree ID="Tower">
    <Sequence>
      <Script code="sorted := 0; step_failed := false"/>
      <GoHome/>
      <Inverter name="until_the_tower_is_gone">
        <KeepRunningUntilFailure>
          <Sequence>
            <ScriptCondition name="blocks_left" code="sorted &lt; 3"/>
            <SubTree ID="ABlockIsSeen"/>
            <Fallback>
              <SubTree ID="SortOneBlockReselecting" distance="{distance}" weights="{weights}" sorted="{sorted}"/>
              <Script name="note_the_failure" code="step_failed := true"/>
            </Fallback>
            <ScriptCondition name="step_succeeded" code="!step_failed"/>
          </Sequence>
        </KeepRunningUntilFailure>
      </Inverter>
      <ScriptCondition name="all_three_blocks_sorted" code="!step_failed &amp;&amp; sorted == 3"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="ABlockIsSeen">
    <Fallback>
      <ObjectsOnTable name="a_block_stands_on_the_table"/>
      <AnyDemoMatches name="a_stack_is_seen"/>
      <!-- A stack no demo matches from the home pose: look at it from above each object on the
           table, stacks included (up to 13 cm, three blocks), until some demo matches. -->
      <Recover name="look_for_the_stack" max_object_height_m="0.13"
               demo="{found_demo}" object="{found_object}" score="{found_score}"/>
    </Fallback>
  </BehaviorTree>
</root>
