# sim_servo/: where the simulation meets the servo library, as library code the commands and
# the tests share: the live scene and the servo and part-replay trials, a simulated recording
# turned into a demonstration, demonstration pools (planning, index, recording jobs), and the
# simulated episode of `servotree run --sim` scored by the simulator's ground truth. The trials
# and the episode drive the robot through the task layer's own loop and judge with ground truth,
# which is why this is not part of nodes/ (nodes never link the simulation).
find_package(nlohmann_json 3 REQUIRED)
file(GLOB sim_servo_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(servotree_sim_servo STATIC ${sim_servo_sources})
add_library(servotree::sim_servo ALIAS servotree_sim_servo)
target_include_directories(servotree_sim_servo PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(servotree_sim_servo PUBLIC servotree::nodes servotree_sim servotree::servo servotree::robot
  servotree::util nlohmann_json::nlohmann_json)
