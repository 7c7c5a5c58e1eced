# SPDX-License-Identifier: MIT
motioncuts_core_library(skeleton
  SOURCES channel.cpp skeleton.cpp
  DEPENDS glm::glm)
