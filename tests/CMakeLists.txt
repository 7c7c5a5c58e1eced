# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# Data paths reach tests as compile definitions, never through the working directory.
add_library(motioncuts_test_support INTERFACE)
target_include_directories(motioncuts_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(motioncuts_test_support INTERFACE
    MOTIONCUTS_SHARED_DATA_DIR="${MOTIONCUTS_SHARED_DATA}"
    MOTIONCUTS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    MOTIONCUTS_DEMO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(motioncuts_test_support INTERFACE GTest::gtest GTest::gtest_main motioncuts::warnings)

# Under AddressSanitizer, Mesa's GL driver is dlclose'd before LeakSanitizer runs, so its
# allocations show up as leaks from "<unknown module>" that no suppression can name. Tests
# that create a GL context keep ASan and UBSan but skip the leak check (see tests/ui).
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  set(MOTIONCUTS_GL_TEST_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# motioncuts_add_test(NAME SOURCES a.cpp b.cpp LIBS lib...): one GoogleTest binary,
# each TEST discovered as its own CTest test.
function(motioncuts_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE motioncuts_test_support ${ARG_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "CI=$ENV{CI}" ${ARG_PROPERTIES})
endfunction()

foreach(dir core/skeleton core/io core/features core/graph core/segment core/eval core/engine core/library app)
  add_subdirectory(${dir})
endforeach()
if(MOTIONCUTS_BUILD_UI)
  add_subdirectory(ui)
endif()
if(MOTIONCUTS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(MOTIONCUTS_INSTALL)
  add_subdirectory(install) # the installed tree and find_package(MotionCuts)
endif()
if(MOTIONCUTS_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
