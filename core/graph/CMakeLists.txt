# SPDX-License-Identifier: MIT
motioncuts_core_library(graph
  SOURCES banded_matrix.cpp
  DEPENDS motioncuts::core_features Eigen3::Eigen)
