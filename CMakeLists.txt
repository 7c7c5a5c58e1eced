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
option(MOTIONCUTS_BUILD_PYTHON "Build the Python module (pybind11; Debian pybind11-dev python3-dev) and its pytest tests" OFF)
option(MOTIONCUTS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(MOTIONCUTS_NATIVE_ARCH "Optimise for the building machine's CPU (-march=native); off for binaries that run elsewhere" OFF)
set(MOTIONCUTS_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Folder holding the real CMU clips (cmu/86, cmu/other); tests skip without it")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra 1.0 REQUIRED CONFIG)
find_package(glm REQUIRED)

# The hot loops are float GEMMs (covariance, w, projection) and Lanczos products: the
# machine's full vector width (AVX2/AVX-512 over x86-64's SSE2) is 1.5x on a whole `segment`
# run (86_01 at 30 fps, README). Results agree to float rounding, not bit for bit.
# GCC 12 warns inside its own AVX-512 headers (bug 105593, '__Y' is / may be used
# uninitialized); the portable dev build keeps those warnings for our code.
if(MOTIONCUTS_NATIVE_ARCH)
  add_compile_options(-march=native -Wno-uninitialized -Wno-maybe-uninitialized)
endif()

# Warnings are a per-target property, applied through this interface target.
add_library(motioncuts_warnings INTERFACE)
target_compile_options(motioncuts_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
    $<$<BOOL:${MOTIONCUTS_WARNINGS_AS_ERRORS}>:-Werror>)
# GCC 12 at -O3 flags "literal" + std::string&& as an overlapping memcpy (bug 105651);
# RelWithDebInfo (dev, -O2) keeps -Wrestrict.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(motioncuts_warnings INTERFACE $<$<CONFIG:Release>:-Wno-restrict>)
endif()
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

# After enable_testing(): it registers the pytest suite (tests/python) with CTest.
if(MOTIONCUTS_BUILD_PYTHON)
  add_subdirectory(app/python)
endif()
