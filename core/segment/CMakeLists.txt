# SPDX-License-Identifier: MIT
motioncuts_core_library(segment
  SOURCES method.cpp baseline_support.cpp pca_segmenter.cpp ppca_segmenter.cpp gmm_segmenter.cpp
    ncut_value.cpp cut_window_ncut.cpp contiguous_segments.cpp spectral_ncut.cpp exact_ncut.cpp behaviour_labels.cpp
  DEPENDS motioncuts::core_graph Eigen3::Eigen Spectra::Spectra)
# `#pragma omp simd` (no OpenMP runtime): the exact DP's per-start costs and block minima
# vectorise at the build's SIMD width.
target_compile_options(motioncuts_core_segment PRIVATE -fopenmp-simd)
