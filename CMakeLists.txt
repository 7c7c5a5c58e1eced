# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(MotionCuts VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MOTIONCUTS_BUILD_UI "Build the Qt editor and its tests" ON)
option(MOTIONCUTS_BUILD_TESTS "Build the test suite" ON)
option(MOTIONCUTS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MOTIONCUTS_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(MOTIONCUTS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(MOTIONCUTS_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Folder holding the real CMU clips (cmu/86, cmu/other); tests skip without it")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra 1.0 REQUIRED CONFIG)
find_package(glm REQUIRED)

# Warnings are a per-target property, applied through this interface target.
add_library(motioncuts_warnings INTERFACE)
target_compile_options(motioncuts_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
    $<$<BOOL:${MOTIONCUTS_WARNINGS_AS_ERRORS}>:-Werror>)
add_library(motioncuts::warnings ALIAS motioncuts_warnings)

add_subdirectory(core)
add_subdirectory(app/motioncuts-cli)
if(MOTIONCUTS_BUILD_UI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent Test)
  add_subdirectory(ui)
  add_subdirectory(app/motioncuts)
endif()

if(MOTIONCUTS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
