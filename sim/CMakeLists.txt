# sim/: the Bullet shape-sorting world, the simulated Panda + gripper, the EGL/OpenGL wrist-camera
# renderer, the scripted expert and the demonstration recorder. Implements robot::Robot.
find_package(PkgConfig REQUIRED)
# Double-precision Bullet: millimetre clearances and 1e-9 repeatability want doubles.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(servotree_sim STATIC ${sim_sources})
add_library(servotree::sim ALIAS servotree_sim)
target_include_directories(servotree_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(servotree_sim
  PUBLIC servotree_robot servotree::util opencv_core opencv_imgproc
  PRIVATE PkgConfig::BULLET PkgConfig::EPOXY NLopt::nlopt nlohmann_json::nlohmann_json opencv_imgcodecs opencv_videoio)
target_compile_definitions(servotree_sim PRIVATE SERVOTREE_SIM_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
