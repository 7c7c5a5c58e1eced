# SPDX-License-Identifier: MIT
motioncuts_add_test(cut_evaluation_test SOURCES cut_evaluation_test.cpp LIBS motioncuts::core_eval)
motioncuts_add_test(frame_accuracy_test SOURCES frame_accuracy_test.cpp LIBS motioncuts::core_eval)
motioncuts_add_test(optimal_assignment_test SOURCES optimal_assignment_test.cpp LIBS motioncuts::core_eval)
motioncuts_add_test(splice_builder_test SOURCES splice_builder_test.cpp LIBS motioncuts::core_eval)
motioncuts_add_test(behaviour_splicer_test SOURCES behaviour_splicer_test.cpp LIBS motioncuts::core_eval)
motioncuts_add_test(sample_summary_test SOURCES sample_summary_test.cpp LIBS motioncuts::core_eval)
