# `cmake --install` puts the engine (library, headers, servotreeConfig.cmake) and the command in
# the prefix, so plugins can be built out of tree with find_package(servotree).
include(CMakePackageConfigHelpers)
# The robotics and task libraries the command links (not part of the engine plugin API, so not
# exported; task plugins are built inside the project for now).
foreach(part robot servo sim nodes)
  if(TARGET servotree_${part})
    get_target_property(part_type servotree_${part} TYPE)
    if(part_type STREQUAL "SHARED_LIBRARY")
      install(TARGETS servotree_${part} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    endif()
  endif()
endforeach()
set(servotree_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/servotree)
install(EXPORT servotreeTargets NAMESPACE servotree:: DESTINATION ${servotree_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/servotreeConfig.cmake.in
  ${CMAKE_BINARY_DIR}/servotreeConfig.cmake INSTALL_DESTINATION ${servotree_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/servotreeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/servotreeConfig.cmake ${CMAKE_BINARY_DIR}/servotreeConfigVersion.cmake
  DESTINATION ${servotree_cmake_dir})
