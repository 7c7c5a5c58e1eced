# SPDX-License-Identifier: MIT
motioncuts_core_library(engine
  SOURCES segmentation_engine.cpp memory_estimate.cpp heap_reuse.cpp parameter_suggestion.cpp result_export.cpp
  DEPENDS motioncuts::core_io motioncuts::core_features motioncuts::core_graph motioncuts::core_segment)
