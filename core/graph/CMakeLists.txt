# SPDX-License-Identifier: MIT
motioncuts_core_library(graph
  SOURCES banded_matrix.cpp frame_similarity.cpp motion_similarity_graph.cpp
  DEPENDS motioncuts::core_features Eigen3::Eigen)
