servotree_add_test(test_sim
  SOURCES test_shapes.cpp test_scene.cpp test_world.cpp test_kinematics.cpp test_sim_robot.cpp test_renderer.cpp test_expert_tower.cpp test_snapshot.cpp
  LIBS servotree_sim)
# The robustness variations: appearance, objects, seeds and bad input.
servotree_add_test(test_variations SOURCES test_variations.cpp LIBS servotree_sim)
# Fidelity against a real Panda over many seeds (physics only).
servotree_add_test(test_sim_physics SOURCES test_physics_fidelity.cpp test_physics_rest.cpp test_expert_tight.cpp test_physics_holding.cpp LIBS servotree_sim)
# Recording into the demo format needs the servo library's demo store.
if(TARGET servotree_servo)
  servotree_add_test(test_sim_record SOURCES test_record.cpp LIBS servotree_sim servotree_servo servotree_nodes
    servotree_sim_servo)
endif()
# The record and sim subcommands, run as a user would.
if(TARGET servotree AND TARGET servotree_servo)
  servotree_add_test(test_sim_cli SOURCES test_sim_cli.cpp test_record_pool.cpp test_run_sim.cpp test_variations_cli.cpp
    LIBS servotree_servo)
  add_dependencies(test_sim_cli servotree)
  target_compile_definitions(test_sim_cli PRIVATE SERVOTREE_CLI="$<TARGET_FILE:servotree>")
endif()
# The tower scene end to end: per-block tower pools and trees/tower.xml, run as a user would.
if(TARGET servotree AND TARGET servotree_servo)
  servotree_add_test(test_run_tower SOURCES test_run_tower.cpp LIBS servotree_servo)
  add_dependencies(test_run_tower servotree)
  target_compile_definitions(test_run_tower PRIVATE SERVOTREE_CLI="$<TARGET_FILE:servotree>")
endif()
