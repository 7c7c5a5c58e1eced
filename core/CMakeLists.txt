# SPDX-License-Identifier: MIT
# core/ is layered: io -> skeleton -> features -> graph -> segment -> eval -> engine -> library.
# Each layer is its own static library so the dependency direction is enforced by the linker;
# motioncuts::core bundles them. Nothing here may include Qt.
# Installed, they are the CMake package MotionCuts (resources/cmake/MotionCutsConfig.cmake.in):
# find_package(MotionCuts) gives MotionCuts::core (and MotionCuts::core_io, ...), headers
# under include/motioncuts with their core/... paths. The same names work when MotionCuts is
# a subdirectory of another project.
function(motioncuts_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(motioncuts_core_${name} STATIC ${ARG_SOURCES})
  add_library(motioncuts::core_${name} ALIAS motioncuts_core_${name})
  add_library(MotionCuts::core_${name} ALIAS motioncuts_core_${name})
  target_include_directories(motioncuts_core_${name} PUBLIC
      $<BUILD_INTERFACE:${MotionCuts_SOURCE_DIR}>
      $<INSTALL_INTERFACE:${MOTIONCUTS_INSTALL_INCLUDEDIR}>)
  target_compile_features(motioncuts_core_${name} PUBLIC cxx_std_20)
  # Warnings are for building MotionCuts, not for its users.
  target_link_libraries(motioncuts_core_${name} PUBLIC ${ARG_DEPENDS} PRIVATE $<BUILD_INTERFACE:motioncuts::warnings>)
  set_target_properties(motioncuts_core_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core_${name})
  set_property(GLOBAL APPEND PROPERTY MOTIONCUTS_CORE_LIBRARIES motioncuts_core_${name})
endfunction()

add_subdirectory(skeleton)
add_subdirectory(io)
add_subdirectory(features)
add_subdirectory(graph)
add_subdirectory(segment)
add_subdirectory(eval)
add_subdirectory(engine)
add_subdirectory(library)

add_library(motioncuts_core INTERFACE)
add_library(motioncuts::core ALIAS motioncuts_core)
add_library(MotionCuts::core ALIAS motioncuts_core)
set_target_properties(motioncuts_core PROPERTIES EXPORT_NAME core)
target_link_libraries(motioncuts_core INTERFACE
    motioncuts::core_skeleton motioncuts::core_io motioncuts::core_features motioncuts::core_graph
    motioncuts::core_segment motioncuts::core_eval motioncuts::core_engine motioncuts::core_library)

if(MOTIONCUTS_INSTALL)
  include(CMakePackageConfigHelpers)
  get_property(core_libraries GLOBAL PROPERTY MOTIONCUTS_CORE_LIBRARIES)
  install(TARGETS ${core_libraries} motioncuts_core EXPORT MotionCutsTargets
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  # Every header keeps its core/... path: #include "core/io/clip_loader.h".
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${MOTIONCUTS_INSTALL_INCLUDEDIR}/core
      COMPONENT development FILES_MATCHING PATTERN "*.h")
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/MotionCuts)
  install(EXPORT MotionCutsTargets NAMESPACE MotionCuts:: DESTINATION ${config_dir}
      FILE MotionCutsTargets.cmake COMPONENT development)
  configure_package_config_file(${MotionCuts_SOURCE_DIR}/resources/cmake/MotionCutsConfig.cmake.in
      ${CMAKE_CURRENT_BINARY_DIR}/MotionCutsConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/MotionCutsConfigVersion.cmake
      VERSION ${MotionCuts_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/MotionCutsConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/MotionCutsConfigVersion.cmake
      DESTINATION ${config_dir} COMPONENT development)
endif()
