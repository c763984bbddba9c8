# Recover in the simulation (test_recover.cpp; docs/recover.md), included from this folder's
# CMakeLists.txt: its own program, so it builds and runs without the other task-node tests. It
# records its demonstration with the expert (sim_servo's recording_to_demo.hpp).
servotree_add_test(test_recover SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_recover.cpp
  LIBS servotree_nodes servotree_sim servotree_servo servotree_sim_servo)
target_include_directories(test_recover PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
