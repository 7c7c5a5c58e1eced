# SPDX-License-Identifier: MIT
motioncuts_add_test(frame_similarity_test SOURCES frame_similarity_test.cpp LIBS motioncuts::core_graph)
motioncuts_add_test(motion_similarity_graph_test SOURCES motion_similarity_graph_test.cpp LIBS motioncuts::core_graph)
motioncuts_add_test(banded_matrix_test SOURCES banded_matrix_test.cpp LIBS motioncuts::core_graph)
