# SPDX-License-Identifier: MIT
motioncuts_add_test(pca_segmenter_test SOURCES pca_segmenter_test.cpp LIBS motioncuts::core_segment)
motioncuts_add_test(ppca_segmenter_test SOURCES ppca_segmenter_test.cpp LIBS motioncuts::core_segment)
motioncuts_add_test(gmm_segmenter_test SOURCES gmm_segmenter_test.cpp LIBS motioncuts::core_segment)
motioncuts_add_test(ncut_value_test SOURCES ncut_value_test.cpp LIBS motioncuts::core_segment)
motioncuts_add_test(contiguous_segments_test SOURCES contiguous_segments_test.cpp LIBS motioncuts::core_segment)
motioncuts_add_test(exact_ncut_test SOURCES exact_ncut_test.cpp LIBS motioncuts::core_segment)
motioncuts_add_test(spectral_ncut_test SOURCES spectral_ncut_test.cpp LIBS motioncuts::core_segment)
motioncuts_add_test(behaviour_labels_test SOURCES behaviour_labels_test.cpp LIBS motioncuts::core_segment)
