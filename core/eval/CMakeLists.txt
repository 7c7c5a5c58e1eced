# SPDX-License-Identifier: MIT
motioncuts_core_library(eval
  SOURCES
  DEPENDS motioncuts::core_io motioncuts::core_segment)
