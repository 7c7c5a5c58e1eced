# SPDX-License-Identifier: MIT
# A library of clips: the folder scan, the persisted library file (.mclib), behaviours grouped
# across clips and the export of every segment. Sits on top of the engine.
motioncuts_core_library(library
  SOURCES
    clip_library.cpp
    parallel_for.cpp
  DEPENDS motioncuts::core_engine motioncuts::core_io motioncuts::core_skeleton)
