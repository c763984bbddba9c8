# The test suite: one GoogleTest program per folder, each test registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# servotree_add_test(NAME SOURCES... LIBS ...): one GoogleTest program, its tests listed in CTest.
function(servotree_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SERVOTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SERVOTREE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${name}."
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

foreach(part util eval engine cli types robot servo sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
# The task nodes run against the real simulation, which only their tests may link.
if(TARGET servotree_sim)
  add_subdirectory(nodes)
  add_subdirectory(sim_servo)
endif()
