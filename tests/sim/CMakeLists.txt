servotree_add_test(test_sim
  SOURCES test_shapes.cpp test_scene.cpp test_world.cpp test_kinematics.cpp test_sim_robot.cpp test_renderer.cpp
  LIBS servotree_sim)
