# SPDX-License-Identifier: MIT
# core/ is layered: io -> skeleton -> features -> graph -> segment -> eval -> engine.
# Each layer is its own static library so the dependency direction is enforced by the linker;
# motioncuts::core bundles them. Nothing here may include Qt.
function(motioncuts_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(motioncuts_core_${name} STATIC ${ARG_SOURCES})
  add_library(motioncuts::core_${name} ALIAS motioncuts_core_${name})
  target_include_directories(motioncuts_core_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(motioncuts_core_${name} PUBLIC ${ARG_DEPENDS} PRIVATE motioncuts::warnings)
  set_target_properties(motioncuts_core_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

add_subdirectory(skeleton)
add_subdirectory(io)
add_subdirectory(features)
add_subdirectory(graph)
add_subdirectory(segment)
add_subdirectory(eval)
add_subdirectory(engine)

add_library(motioncuts_core INTERFACE)
add_library(motioncuts::core ALIAS motioncuts_core)
target_link_libraries(motioncuts_core INTERFACE
    motioncuts::core_skeleton motioncuts::core_io motioncuts::core_features motioncuts::core_graph
    motioncuts::core_segment motioncuts::core_eval motioncuts::core_engine)
