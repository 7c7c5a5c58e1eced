# SPDX-License-Identifier: MIT
motioncuts_core_library(features
  SOURCES feature_set.cpp
  DEPENDS motioncuts::core_skeleton Eigen3::Eigen)
