# SPDX-License-Identifier: MIT
motioncuts_core_library(graph
  SOURCES banded_matrix.cpp frame_similarity.cpp motion_similarity_graph.cpp
  DEPENDS motioncuts::core_features Eigen3::Eigen)
# `#pragma omp simd` (vectorised sums in BandedMatrix::multiply) without OpenMP's runtime.
target_compile_options(motioncuts_core_graph PRIVATE -fopenmp-simd)
