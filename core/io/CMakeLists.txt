# SPDX-License-Identifier: MIT
motioncuts_core_library(io
  SOURCES parse_error.cpp
  DEPENDS motioncuts::core_skeleton)
