# Engine tests: every tests/engine/test_*.cpp goes into one program, each test listed in CTest.
file(GLOB engine_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(engine_test_libs servotree::engine)
# The Groot2 publisher test talks to it with a ZeroMQ client of its own.
if(SERVOTREE_HAVE_ZMQ)
  find_package(cppzmq REQUIRED)  # its target is local to the folder that finds it
  list(APPEND engine_test_libs cppzmq ${TINYXML2_LIBRARY})
else()
  list(REMOVE_ITEM engine_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_groot2_publisher.cpp)
endif()
servotree_add_test(test_engine SOURCES ${engine_tests} LIBS ${engine_test_libs})
# The plugin tests load the example plugin.
if(TARGET custom_nodes)
  add_dependencies(test_engine custom_nodes)
endif()
