# SPDX-License-Identifier: MIT
motioncuts_core_library(features
  SOURCES feature_set.cpp quaternion_features.cpp principal_axes.cpp windowed_rows.cpp feature_extractor.cpp
  DEPENDS motioncuts::core_skeleton Eigen3::Eigen Spectra::Spectra)
