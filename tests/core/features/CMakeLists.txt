# SPDX-License-Identifier: MIT
motioncuts_add_test(quaternion_features_test SOURCES quaternion_features_test.cpp LIBS motioncuts::core_features motioncuts::core_io)
motioncuts_add_test(feature_extractor_test SOURCES feature_extractor_test.cpp LIBS motioncuts::core_features motioncuts::core_io)
motioncuts_add_test(windowed_rows_test SOURCES windowed_rows_test.cpp LIBS motioncuts::core_features motioncuts::core_io)
