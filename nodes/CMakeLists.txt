# nodes/: the task layer that binds the engine to the servo library and the robot. It never links
# the simulation: a node sees only what a real robot sees (tests/nodes checks this).
file(GLOB_RECURSE nodes_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(servotree_nodes SHARED ${nodes_sources})
add_library(servotree::nodes ALIAS servotree_nodes)
target_include_directories(servotree_nodes PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(servotree_nodes PUBLIC servotree::engine servotree::servo servotree::robot PRIVATE servotree::util)
# The learned distance's shipped weights, read in place like the shipped scenes.
target_compile_definitions(servotree_nodes PRIVATE SERVOTREE_WEIGHTS_DIR="${PROJECT_SOURCE_DIR}/weights")
