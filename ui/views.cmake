# SPDX-License-Identifier: MIT
# Owned by the views engineer; included by ui/CMakeLists.txt after motioncuts_ui exists.
# Adds the view files not in MOTIONCUTS_UI_VIEW_SOURCES and the embedded GLSL shaders
# (resources/shaders.qrc, compiled by AUTORCC and initialised with Q_INIT_RESOURCE(shaders)).
target_sources(motioncuts_ui PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/skeleton_gl_widget.h
    ${CMAKE_CURRENT_LIST_DIR}/skeleton_gl_widget.cpp
    ${CMAKE_CURRENT_LIST_DIR}/../resources/shaders.qrc)
