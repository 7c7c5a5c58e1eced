# SPDX-License-Identifier: MIT
motioncuts_add_test(parameter_suggestion_test SOURCES parameter_suggestion_test.cpp
  LIBS motioncuts::core_engine motioncuts::core_eval)
