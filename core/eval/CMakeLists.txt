# SPDX-License-Identifier: MIT
motioncuts_core_library(eval
  SOURCES cut_evaluation.cpp frame_accuracy.cpp label_contingency.cpp sample_summary.cpp optimal_assignment.cpp
  DEPENDS motioncuts::core_io motioncuts::core_segment)
# Splices of several clips with known junction cuts (evaluate-splices); needs forward kinematics.
target_sources(motioncuts_core_eval PRIVATE splice_builder.cpp behaviour_splicer.cpp splice_catalogue.cpp)
target_link_libraries(motioncuts_core_eval PUBLIC motioncuts::core_skeleton)
