# End-to-end tests of the `servotree` command on the shipped trees and examples.
servotree_add_test(test_cli SOURCES test_cli_run.cpp test_cli_errors.cpp test_cli_nodes.cpp LIBS servotree::engine)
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
