# SPDX-License-Identifier: MIT
motioncuts_add_test(clip_library_test SOURCES clip_library_test.cpp LIBS motioncuts::core_library)
motioncuts_add_test(parallel_for_test SOURCES parallel_for_test.cpp LIBS motioncuts::core_library)
motioncuts_add_test(serial_task_queue_test SOURCES serial_task_queue_test.cpp LIBS motioncuts::core_library)
motioncuts_add_test(library_file_test SOURCES library_file_test.cpp LIBS motioncuts::core_library)
find_package(nlohmann_json 3 REQUIRED)
# Reads every exported file back with the core readers; the JSON manifest with nlohmann-json.
motioncuts_add_test(library_exporter_test SOURCES library_exporter_test.cpp
  LIBS motioncuts::core_library nlohmann_json::nlohmann_json)
# On real data: the CMU subject-86 trials with their ground truth (adjusted Rand index).
motioncuts_add_test(library_behaviours_test SOURCES library_behaviours_test.cpp
  LIBS motioncuts::core_library motioncuts::core_eval)
motioncuts_add_test(library_updater_test SOURCES library_updater_test.cpp LIBS motioncuts::core_library)
