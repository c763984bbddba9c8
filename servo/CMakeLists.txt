# servo/: the perception/servo library (optical flow, RGB-D geometry, rigid fitting, FlowControl
# servoing, demonstration store, demo-selection distances). It knows nothing of trees or robots.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs video optflow)
find_package(nlohmann_json 3 REQUIRED)
# Table-top point-cloud clustering (table_clusters.cpp only, so PCL stays out of the public headers).
# VTK is only an optional dependency of the components used here, and Debian's VTK 9.1 config
# fails in a C++-only project (its MPI target needs the C language), so it is not looked for.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK TRUE)
find_package(PCL 1.13 REQUIRED COMPONENTS common segmentation search kdtree sample_consensus filters)
unset(CMAKE_DISABLE_FIND_PACKAGE_VTK)

file(GLOB_RECURSE servo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(servotree_servo SHARED ${servo_sources})
add_library(servotree::servo ALIAS servotree_servo)
set_target_properties(servotree_servo PROPERTIES OUTPUT_NAME servotree_servo EXPORT_NAME servo)
target_include_directories(servotree_servo
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(servotree_servo
  PUBLIC servotree::types Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE servotree::util opencv_video opencv_optflow nlohmann_json::nlohmann_json ${PCL_LIBRARIES})
target_include_directories(servotree_servo SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(servotree_servo PRIVATE ${PCL_DEFINITIONS})
