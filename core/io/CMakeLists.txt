# SPDX-License-Identifier: MIT
# One source per line, so readers and writers can be added without conflicts.
motioncuts_core_library(io
  SOURCES
    parse_error.cpp
    text_file.cpp
    text_scanner.cpp
    asf_reader.cpp
    amc_reader.cpp
    bvh_reader.cpp
    clip_loader.cpp
    ground_truth_reader.cpp
    atomic_file_writer.cpp
    asf_writer.cpp
    amc_writer.cpp
    bvh_writer.cpp
    cuts_writer.cpp
    demo_clip.cpp
  DEPENDS motioncuts::core_skeleton)
