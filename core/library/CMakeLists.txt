# SPDX-License-Identifier: MIT
# A library of clips: the folder scan, the persisted library file (.mclib), behaviours grouped
# across clips and the export of every segment. Sits on top of the engine.
motioncuts_core_library(library
  SOURCES
    clip_library.cpp
    library_state.cpp
    library_file.cpp
    library_exporter.cpp
    library_behaviours.cpp
    library_updater.cpp
    parallel_for.cpp
    serial_task_queue.cpp
  DEPENDS motioncuts::core_engine motioncuts::core_io motioncuts::core_skeleton)
# The library file is JSON (nlohmann-json), kept out of the public headers as in core/io.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(motioncuts_core_library PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
