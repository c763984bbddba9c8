# Node plugins built with the project; the engine-only plugin also builds out of tree against an
# installed servotree (find_package), see README.md in this folder.
cmake_minimum_required(VERSION 3.22)
if(NOT TARGET servotree::engine)
  project(servotree_custom_node LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  find_package(servotree REQUIRED)
endif()

add_library(custom_nodes MODULE custom_nodes.cpp)
target_link_libraries(custom_nodes PRIVATE servotree::engine)
# The plugin exports one C symbol; hide the rest.
set_target_properties(custom_nodes PROPERTIES CXX_VISIBILITY_PRESET hidden PREFIX "lib")

# A task-node plugin: its nodes share the host's TaskContext, so it links the task layer
# (servotree::nodes), which the installed package does not export yet.
if(TARGET servotree::nodes)
  add_library(task_nodes MODULE task_nodes.cpp)
  target_link_libraries(task_nodes PRIVATE servotree::nodes)
  set_target_properties(task_nodes PROPERTIES CXX_VISIBILITY_PRESET hidden PREFIX "lib")
endif()
