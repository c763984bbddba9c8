# End-to-end tests of the `servotree` command on the shipped trees and examples.
set(cli_tests test_cli_run.cpp test_cli_errors.cpp test_cli_nodes.cpp)
set(cli_test_libs servotree::engine)
# `run --groot2` is watched by a ZeroMQ client of the test's own, which reads the tree as XML.
if(SERVOTREE_HAVE_ZMQ)
  find_package(cppzmq REQUIRED)  # its target is local to the folder that finds it
  list(APPEND cli_tests test_cli_groot2.cpp)
  list(APPEND cli_test_libs cppzmq ${TINYXML2_LIBRARY})
endif()
servotree_add_test(test_cli SOURCES ${cli_tests} LIBS ${cli_test_libs})
# The Groot2 client the publisher's own test uses.
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
target_compile_definitions(test_cli PRIVATE
  SERVOTREE_EXE="$<TARGET_FILE:servotree>"
  SERVOTREE_EXAMPLE_PLUGIN="$<TARGET_FILE:custom_nodes>")
add_dependencies(test_cli servotree custom_nodes)

# Installing the engine and building the example plugin out of tree with find_package.
add_test(NAME test_cli.OutOfTreePluginBuildsAgainstInstalledEngine
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/out_of_tree
    -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.cmake)

# `servotree eval` end to end (tests/cli/test_eval.cpp): real episodes on a pool of one scene,
# recorded once by the fixture below and kept between runs (a rerun records nothing).
if(TARGET servotree_sim)
  find_package(nlohmann_json 3 REQUIRED)
  set(eval_pool ${CMAKE_CURRENT_BINARY_DIR}/eval_pool)
  add_executable(test_eval test_eval.cpp test_eval_slurm.cpp)
  target_link_libraries(test_eval PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_eval PRIVATE
    SERVOTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SERVOTREE_BINARY_DIR="${PROJECT_BINARY_DIR}"
    SERVOTREE_EXE="$<TARGET_FILE:servotree>" SERVOTREE_CLI="$<TARGET_FILE:servotree>" EVAL_TEST_POOL="${eval_pool}")
  # runCli / runShell (tests/sim/cli_run.hpp) and the evaluation tests' own helpers.
  target_include_directories(test_eval PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(test_eval servotree)
  add_test(NAME test_eval.RecordPool COMMAND servotree record --seeds 3 --objects all -j 2 --out ${eval_pool})
  set_tests_properties(test_eval.RecordPool PROPERTIES FIXTURES_SETUP eval_pool)
  gtest_discover_tests(test_eval DISCOVERY_MODE PRE_TEST TEST_PREFIX "test_eval."
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES FIXTURES_REQUIRED eval_pool)
endif()
