# eval/: the evaluation of docs/eval.md, which `servotree eval` and `eval merge` drive: the
# configuration and its results folder, the episodes run as `servotree run` worker processes,
# the rows, summary, plots and shards merged. It knows nothing of trees or the simulator (the
# episodes do): servotree_util, nlohmann_json, the standard library and POSIX only.
find_package(nlohmann_json 3 REQUIRED)
add_library(servotree_eval STATIC
  src/config.cpp src/config_options.cpp src/tree_hash.cpp src/statistics.cpp src/episode_record.cpp
  src/rows.cpp src/summary.cpp src/summary_markdown.cpp src/step_files.cpp src/plots.cpp src/report.cpp
  src/results_folder.cpp src/merge.cpp src/progress.cpp src/runner.cpp src/demo_origins.cpp)
add_library(servotree::eval ALIAS servotree_eval)
set_target_properties(servotree_eval PROPERTIES EXPORT_NAME eval)
target_include_directories(servotree_eval PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(servotree_eval PUBLIC nlohmann_json::nlohmann_json PRIVATE servotree_util)
