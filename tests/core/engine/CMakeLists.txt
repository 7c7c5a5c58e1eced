# SPDX-License-Identifier: MIT
motioncuts_add_test(parameter_suggestion_test SOURCES parameter_suggestion_test.cpp
  LIBS motioncuts::core_engine motioncuts::core_eval)
motioncuts_add_test(segmentation_engine_test SOURCES segmentation_engine_test.cpp
  LIBS motioncuts::core_engine motioncuts::core_io)
motioncuts_add_test(solver_comparison_test SOURCES solver_comparison_test.cpp
  LIBS motioncuts::core_engine motioncuts::core_io)
motioncuts_add_test(paper_targets_test SOURCES paper_targets_test.cpp
  LIBS motioncuts::core_engine motioncuts::core_eval motioncuts::core_io)
motioncuts_add_test(format_neutral_segmentation_test SOURCES format_neutral_segmentation_test.cpp
  LIBS motioncuts::core_engine motioncuts::core_io)
# Real threads on the engine; the tsan preset runs it under ThreadSanitizer.
motioncuts_add_test(engine_concurrency_test SOURCES engine_concurrency_test.cpp
  LIBS motioncuts::core_engine motioncuts::core_io PROPERTIES LABELS concurrency)
motioncuts_add_test(heap_reuse_test SOURCES heap_reuse_test.cpp LIBS motioncuts::core_engine)
