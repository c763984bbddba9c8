# Benchmarks (Google Benchmark). Not run by CTest: run them by hand, see docs/benchmarks.md.
find_package(benchmark REQUIRED)

# servotree_add_bench(NAME SOURCES... LIBS ...)
function(servotree_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE SERVOTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

foreach(part engine servo sim nodes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
