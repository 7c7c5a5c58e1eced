# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
# HOMEPAGE_URL (the .deb's Homepage, the AppStream url; the AppStream id
# io.github.motioncuts.MotionCuts follows it) is a placeholder until the project has a public home.
project(MotionCuts VERSION 0.1.0 LANGUAGES CXX
    DESCRIPTION "Motion-capture segmentation into behaviours with normalized cuts"
    HOMEPAGE_URL "https://github.com/motioncuts/motioncuts")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# As a subdirectory of another project (add_subdirectory, FetchContent) only the core and
# the CLI build by default; the editor, tests, benchmarks and install rules are opt-in there.
option(MOTIONCUTS_BUILD_UI "Build the Qt editor and its tests" ${PROJECT_IS_TOP_LEVEL})
option(MOTIONCUTS_BUILD_CLI "Build motioncuts-cli (needs CLI11 and nlohmann-json)" ON)
option(MOTIONCUTS_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(MOTIONCUTS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(MOTIONCUTS_INSTALL "Generate install rules (cmake --install, cpack)" ${PROJECT_IS_TOP_LEVEL})
option(MOTIONCUTS_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(MOTIONCUTS_BUILD_PYTHON "Build the Python module (pybind11; Debian pybind11-dev python3-dev) and its pytest tests" OFF)
option(MOTIONCUTS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(MOTIONCUTS_STATIC_CLI "Link motioncuts-cli statically (Linux): no dynamic loading at start-up; off for sanitizer builds" OFF)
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

# About 60 test programs, the editor and the Python module link with debug info: BFD ld
# takes 6.8 s for motioncuts_cli_test where lld takes 1.2 s, which is minutes of every clean
# build on two cores. lld (Debian lld) is used when the compiler accepts it.
option(MOTIONCUTS_USE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(MOTIONCUTS_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld MOTIONCUTS_LINKER_LLD)
  if(MOTIONCUTS_LINKER_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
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

include(GNUInstallDirs)
# Headers under include/motioncuts, keeping their core/... paths (no bare include/core).
set(MOTIONCUTS_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/motioncuts)

add_subdirectory(core)
if(MOTIONCUTS_BUILD_CLI)
  add_subdirectory(app/motioncuts-cli)
endif()
if(MOTIONCUTS_BUILD_UI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL Concurrent Test)
  add_subdirectory(ui)
  add_subdirectory(app/motioncuts)
endif()
if(MOTIONCUTS_INSTALL)
  add_subdirectory(resources) # data, desktop integration, man pages; then CPack
endif()

if(MOTIONCUTS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After enable_testing(): it registers the pytest suite (tests/python) with CTest.
if(MOTIONCUTS_BUILD_PYTHON)
  add_subdirectory(app/python)
endif()

if(MOTIONCUTS_INSTALL)
  include(resources/cmake/Packaging.cmake)
endif()
