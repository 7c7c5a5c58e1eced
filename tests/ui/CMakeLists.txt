# SPDX-License-Identifier: MIT
# GUI tests. The view widgets' tests live in views/ (owned by the views engineer).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/views/CMakeLists.txt)
  add_subdirectory(views)
endif()
