# SPDX-License-Identifier: MIT
motioncuts_core_library(segment
  SOURCES method.cpp
  DEPENDS motioncuts::core_graph Eigen3::Eigen Spectra::Spectra)
