# types/: the few value types robot/ and servo/ both speak (camera intrinsics, one RGB-D
# observation, the gripper command), so the task layer hands a robot's observation to the servo
# library as it is, with no conversion and no third copy.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core)

add_library(servotree_types STATIC src/camera_intrinsics.cpp src/gripper.cpp)
add_library(servotree::types ALIAS servotree_types)
set_target_properties(servotree_types PROPERTIES EXPORT_NAME types)
target_include_directories(servotree_types PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(servotree_types PUBLIC Eigen3::Eigen opencv_core)
