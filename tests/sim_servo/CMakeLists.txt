# sim_servo/: where the simulation meets the servo library. Closed-loop servoing through the
# Robot interface (the keyframe and part-replay trials), and the pieces of demonstration pools.
servotree_add_test(test_sim_servo SOURCES test_servo_closed_loop.cpp test_pools.cpp test_servo_check.cpp test_footprint.cpp test_camera_mounting.cpp test_episode_steps.cpp LIBS servotree_sim_servo)
target_include_directories(test_sim_servo PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
