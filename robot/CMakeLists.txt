# robot/: the Robot interface every task node moves a robot through (docs/architecture.md,
# "The Robot interface").
# Header-mostly; the small sources hold the workspace check and the gripper-down pose helpers.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core)

add_library(servotree_robot STATIC src/workspace.cpp src/pose.cpp)
add_library(servotree::robot ALIAS servotree_robot)
target_include_directories(servotree_robot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(servotree_robot PUBLIC servotree::types Eigen3::Eigen opencv_core)
