# SPDX-License-Identifier: MIT
motioncuts_core_library(eval
  SOURCES cut_evaluation.cpp frame_accuracy.cpp optimal_assignment.cpp
  DEPENDS motioncuts::core_io motioncuts::core_segment)
