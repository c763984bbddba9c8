cmake_minimum_required(VERSION 3.22)
project(servotree VERSION 0.1.0 LANGUAGES CXX)

# servotree: a behaviour-tree task executive for conditional visual servoing.
# Folders and who may depend on whom: see docs/architecture.md.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SERVOTREE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SERVOTREE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SERVOTREE_BUILD_EXAMPLES "Build the examples" ON)
option(SERVOTREE_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Installed programs find the installed libraries next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_compile_options(-Wall -Wextra)

add_subdirectory(util)
add_subdirectory(eval)
add_subdirectory(engine)
foreach(part types robot servo sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
add_subdirectory(nodes)
if(TARGET servotree_sim)
  add_subdirectory(sim_servo)
endif()
add_subdirectory(cli)

if(SERVOTREE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SERVOTREE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SERVOTREE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SERVOTREE_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/install.cmake)
