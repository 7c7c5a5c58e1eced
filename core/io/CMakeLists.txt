# SPDX-License-Identifier: MIT
# One source per line, so readers and writers can be added without conflicts.
motioncuts_core_library(io
  SOURCES
    parse_error.cpp
    text_file.cpp
    text_scanner.cpp
    csv_reader.cpp
    csv_writer.cpp
    asf_reader.cpp
    amc_reader.cpp
    bvh_reader.cpp
    clip_loader.cpp
    ground_truth_reader.cpp
    file_system.cpp
    scoped_file_system.cpp
    atomic_file_writer.cpp
    atomic_file_set.cpp
    asf_writer.cpp
    amc_writer.cpp
    bvh_writer.cpp
    cuts_writer.cpp
    clip_range_export.cpp
    demo_clip.cpp
  DEPENDS motioncuts::core_skeleton)
# JSON is read (ground truth) and written (cut lists) with nlohmann-json; it stays out of the
# public headers, so users of the core do not need it.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(motioncuts_core_io PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
