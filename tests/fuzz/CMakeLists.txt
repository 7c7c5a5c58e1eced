# SPDX-License-Identifier: MIT
# libFuzzer targets for the readers (-DMOTIONCUTS_BUILD_FUZZERS=ON, clang only).
# tests/fuzz/run_fuzzers.sh configures a separate build with the core libraries instrumented too
# (CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined) and runs every target.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MOTIONCUTS_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

function(motioncuts_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${name} PRIVATE MOTIONCUTS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} motioncuts::warnings)
endfunction()

motioncuts_add_fuzzer(fuzz_asf_reader SOURCES fuzz_asf_reader.cpp LIBS motioncuts::core_io)
motioncuts_add_fuzzer(fuzz_amc_reader SOURCES fuzz_amc_reader.cpp LIBS motioncuts::core_io)
motioncuts_add_fuzzer(fuzz_bvh_reader SOURCES fuzz_bvh_reader.cpp LIBS motioncuts::core_io)
motioncuts_add_fuzzer(fuzz_ground_truth_reader SOURCES fuzz_ground_truth_reader.cpp LIBS motioncuts::core_io)
