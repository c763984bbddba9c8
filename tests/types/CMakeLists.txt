# Unit tests of the value types robot/ and servo/ share (types/): camera intrinsics, the gripper
# command, the observation.
servotree_add_test(test_types SOURCES test_camera_intrinsics.cpp test_gripper.cpp test_observation.cpp
  LIBS servotree::types)
