servotree_add_test(test_robot SOURCES test_workspace.cpp test_pose.cpp LIBS servotree_robot)
