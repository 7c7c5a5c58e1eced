# SPDX-License-Identifier: MIT
# Google Benchmark programs. Run them by hand (they are not CTest tests: speed is measured
# here, never asserted in unit tests), e.g. ./read_benchmark --benchmark_min_time=1
find_package(benchmark REQUIRED)

# motioncuts_add_benchmark(NAME SOURCES a.cpp ... LIBS lib...): one benchmark executable with
# the shared data folder as the MOTIONCUTS_SHARED_DATA_DIR compile definition.
function(motioncuts_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE MOTIONCUTS_SHARED_DATA_DIR="${MOTIONCUTS_SHARED_DATA}")
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_LIBS} motioncuts::warnings)
endfunction()

motioncuts_add_benchmark(read_benchmark SOURCES read_benchmark.cpp LIBS motioncuts::core_io)

# MSG heatmap image build and repaint at N = 5,000 (views engineer; needs the Qt UI).
if(TARGET motioncuts::ui)
  motioncuts_add_benchmark(heatmap_benchmark SOURCES heatmap_benchmark.cpp LIBS motioncuts::ui)
endif()
motioncuts_add_benchmark(segment_benchmark SOURCES segment_benchmark.cpp LIBS motioncuts::core_segment motioncuts::core_engine)
motioncuts_add_benchmark(baseline_benchmark SOURCES baseline_benchmark.cpp
  LIBS motioncuts::core_segment motioncuts::core_features motioncuts::core_io)
# Feature extraction and its PCA on 86_01 at 30 and 120 fps.
motioncuts_add_benchmark(feature_benchmark SOURCES feature_benchmark.cpp
  LIBS motioncuts::core_features motioncuts::core_io)
# Time from a cancel request to the engine returning (stale jobs in the editor).
motioncuts_add_benchmark(cancel_benchmark SOURCES cancel_benchmark.cpp LIBS motioncuts::core_engine motioncuts::core_io)
