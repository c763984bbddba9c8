# The `servotree` command. Each subcommand is one cmd_*.cpp file; the ones that need the
# servo library or the simulation live in servo/ and sim/ subfolders, built when those parts are.
file(GLOB core_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(servotree main.cpp command.cpp args.cpp run_options.cpp tree_loading.cpp sim_host.cpp stop_signal.cpp
  ${core_commands})
target_link_libraries(servotree PRIVATE servotree::engine servotree::nodes servotree::util)
foreach(part robot servo sim)
  if(TARGET servotree_${part})
    target_link_libraries(servotree PRIVATE servotree_${part})
    file(GLOB part_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/cmd_*.cpp)
    target_sources(servotree PRIVATE ${part_commands})
  endif()
endforeach()
# Helpers of the commands, not commands of their own: record's pools, run's simulated episode.
if(TARGET servotree_sim)
  target_sources(servotree PRIVATE sim/pool_printing.cpp sim/default_pool.cpp sim/record_pool_form.cpp sim/sim_episode.cpp)
  target_link_libraries(servotree PRIVATE servotree_sim_servo)
  # The evaluation's commands (docs/eval.md); the eval library runs, scores and summarises.
  find_package(nlohmann_json 3 REQUIRED)
  file(GLOB eval_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eval/cmd_*.cpp)
  target_sources(servotree PRIVATE ${eval_commands} eval/eval_printing.cpp)
  target_link_libraries(servotree PRIVATE servotree::eval nlohmann_json::nlohmann_json)
endif()
target_include_directories(servotree PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
install(TARGETS servotree RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
