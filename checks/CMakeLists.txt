# checks/: the servo checks in the simulation, as library code the `servotree sim servo-check`
# command and the tests share: the live scene a check runs in, the closed-loop keyframe trial and
# the whole-part replay trial. Both drive the robot through the task layer's own loop
# (nodes::TrackerDriver, nodes::HeldWidth) and judge with the simulator's ground truth, which is
# why this is not part of nodes/ (nodes never link the simulation).
add_library(servotree_checks STATIC src/live_scene.cpp src/servo_trial.cpp src/part_replay_trial.cpp)
add_library(servotree::checks ALIAS servotree_checks)
target_include_directories(servotree_checks PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(servotree_checks PUBLIC servotree::nodes servotree_sim servotree::servo servotree::robot)
