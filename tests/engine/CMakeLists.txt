# Engine tests: every tests/engine/test_*.cpp goes into one program, each test listed in CTest.
file(GLOB engine_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
servotree_add_test(test_engine SOURCES ${engine_tests} LIBS servotree::engine)
# The plugin tests load the example plugin.
if(TARGET custom_nodes)
  add_dependencies(test_engine custom_nodes)
endif()
