# SPDX-License-Identifier: MIT
motioncuts_core_library(skeleton
  SOURCES channel.cpp skeleton.cpp forward_kinematics.cpp
  DEPENDS glm::glm)
