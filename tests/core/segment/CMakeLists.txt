# SPDX-License-Identifier: MIT
motioncuts_add_test(pca_segmenter_test SOURCES pca_segmenter_test.cpp LIBS motioncuts::core_segment)
motioncuts_add_test(ppca_segmenter_test SOURCES ppca_segmenter_test.cpp LIBS motioncuts::core_segment)
motioncuts_add_test(gmm_segmenter_test SOURCES gmm_segmenter_test.cpp LIBS motioncuts::core_segment)
