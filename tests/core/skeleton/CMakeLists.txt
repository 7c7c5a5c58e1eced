# SPDX-License-Identifier: MIT
motioncuts_add_test(forward_kinematics_test
  SOURCES forward_kinematics_test.cpp
  LIBS motioncuts::core_skeleton motioncuts::core_io Eigen3::Eigen)
motioncuts_add_test(clip_conventions_test
  SOURCES clip_conventions_test.cpp
  LIBS motioncuts::core_skeleton motioncuts::core_io)
motioncuts_add_test(interpolated_motion_test
  SOURCES interpolated_motion_test.cpp
  LIBS motioncuts::core_skeleton motioncuts::core_io)
motioncuts_add_test(recentred_motion_test
  SOURCES recentred_motion_test.cpp
  LIBS motioncuts::core_skeleton motioncuts::core_io)
