# SPDX-License-Identifier: MIT
motioncuts_core_library(engine
  SOURCES segmentation_engine.cpp
  DEPENDS motioncuts::core_io motioncuts::core_features motioncuts::core_graph motioncuts::core_segment)
