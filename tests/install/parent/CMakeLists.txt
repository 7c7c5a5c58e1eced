# SPDX-License-Identifier: MIT
# A project that holds MotionCuts as a subdirectory (configured only, by tests/install):
# the core and the CLI are there, the editor, tests, benchmarks and install rules are not.
cmake_minimum_required(VERSION 3.25)
project(MotionCutsParent LANGUAGES CXX)

add_subdirectory(${MOTIONCUTS_SOURCE_DIR} motioncuts)

foreach(target MotionCuts::core motioncuts::core motioncuts-cli)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "no ${target} from the MotionCuts subdirectory")
  endif()
endforeach()
foreach(target motioncuts motioncuts_ui motioncuts_man_pages)
  if(TARGET ${target})
    message(FATAL_ERROR "${target} is built by default in a MotionCuts subdirectory")
  endif()
endforeach()
foreach(option MOTIONCUTS_BUILD_UI MOTIONCUTS_BUILD_TESTS MOTIONCUTS_BUILD_BENCHMARKS MOTIONCUTS_INSTALL)
  if(${option})
    message(FATAL_ERROR "${option} defaults to ON in a MotionCuts subdirectory")
  endif()
endforeach()
add_executable(parent_uses_core ${CMAKE_CURRENT_LIST_DIR}/../consumer/main.cpp)
target_link_libraries(parent_uses_core PRIVATE MotionCuts::core)
message(STATUS "MotionCuts as a subdirectory: core and CLI only")
