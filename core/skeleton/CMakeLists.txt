# SPDX-License-Identifier: MIT
motioncuts_core_library(skeleton
  SOURCES channel.cpp skeleton.cpp acclaim_skeleton.cpp forward_kinematics.cpp clip_conventions.cpp
    resampled_motion.cpp interpolated_motion.cpp recentred_motion.cpp
  DEPENDS glm::glm)
