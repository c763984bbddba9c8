# engine/: the behaviour-tree core (BehaviorTree.CPP v4 XML, nodes, blackboard, scripting,
# factory, plugins, loggers). It links no robotics library; only tinyxml2, the standard library
# and util/ (valid UTF-8 and JSON string literals, linked in privately).
find_package(Threads REQUIRED)
find_path(TINYXML2_INCLUDE_DIR tinyxml2.h REQUIRED)
find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)

# ZeroMQ (Debian: cppzmq-dev, libzmq3-dev) serves live monitoring to Groot2; without it the
# engine builds and the Groot2 publisher says, when created, that it is missing.
find_package(cppzmq QUIET)

file(GLOB_RECURSE engine_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(cppzmq_FOUND)
  list(REMOVE_ITEM engine_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/groot2/publisher_unavailable.cpp)
else()
  message(STATUS "engine: cppzmq not found; the Groot2 publisher is left out")
  list(REMOVE_ITEM engine_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/groot2/publisher.cpp)
endif()
add_library(servotree_engine SHARED ${engine_sources})
add_library(servotree::engine ALIAS servotree_engine)
set_target_properties(servotree_engine PROPERTIES OUTPUT_NAME servotree_engine EXPORT_NAME engine)
target_include_directories(servotree_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${TINYXML2_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(servotree_engine PUBLIC Threads::Threads ${CMAKE_DL_LIBS} PRIVATE ${TINYXML2_LIBRARY} servotree::util)
if(cppzmq_FOUND)
  target_link_libraries(servotree_engine PRIVATE cppzmq)
endif()
# Lets the tests and benchmarks that need a ZeroMQ client know whether they have one.
set(SERVOTREE_HAVE_ZMQ ${cppzmq_FOUND} CACHE INTERNAL "the engine's Groot2 publisher speaks ZeroMQ")
install(TARGETS servotree_engine EXPORT servotreeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
