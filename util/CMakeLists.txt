# util/: small pieces every other part may use and none should write twice: seed lists, atomic
# file writes, the child-process worker pool with its progress line, JSON string literals and
# the seed mix, valid UTF-8. Standard library, POSIX and the header-only nlohmann_json only.
find_package(nlohmann_json 3 REQUIRED)
add_library(servotree_util STATIC src/seed_list.cpp src/atomic_write.cpp src/child_processes.cpp
  src/progress_line.cpp src/json_text.cpp src/utf8.cpp)
add_library(servotree::util ALIAS servotree_util)
set_target_properties(servotree_util PROPERTIES EXPORT_NAME util)
target_include_directories(servotree_util PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(servotree_util PRIVATE nlohmann_json::nlohmann_json)
