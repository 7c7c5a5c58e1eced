# SPDX-License-Identifier: MIT
# Tests of the view widgets (ui/similarity_plot, msg_heatmap, heatmap_image, colour_map,
# orbit_camera, skeleton_view, skeleton_poses, ruler_ticks). The offscreen ones run under QT_QPA_PLATFORM=offscreen (set
# by views_test_main.cpp); the OpenGL one runs under xvfb-run.
motioncuts_add_test(motioncuts_views_test
  SOURCES
    views_test_main.cpp
    orbit_camera_test.cpp
    colour_map_test.cpp
    heatmap_image_test.cpp
    similarity_plot_test.cpp
    msg_heatmap_test.cpp
    skeleton_view_message_test.cpp
    skeleton_poses_test.cpp
    ruler_ticks_test.cpp
  LIBS motioncuts::ui Qt6::Test)

# GL: a plain add_test, since gtest discovery would start the binary without a display.
add_executable(motioncuts_skeleton_view_gl_test skeleton_view_gl_test.cpp)
target_link_libraries(motioncuts_skeleton_view_gl_test PRIVATE motioncuts_test_support motioncuts::ui Qt6::Test)
find_program(MOTIONCUTS_XVFB_RUN xvfb-run)
if(MOTIONCUTS_XVFB_RUN)
  add_test(NAME SkeletonViewGl COMMAND ${MOTIONCUTS_XVFB_RUN} -a -s "-screen 0 1280x1024x24"
           $<TARGET_FILE:motioncuts_skeleton_view_gl_test>)
else()
  # No X server to offer: skip with a message, or fail under CI=true.
  add_test(NAME SkeletonViewGl COMMAND ${CMAKE_COMMAND} -E env
           sh -c "echo 'xvfb-run not found: SkeletonView OpenGL test skipped'; [ \"$CI\" = true ] && exit 1; exit 77")
  set_tests_properties(SkeletonViewGl PROPERTIES SKIP_RETURN_CODE 77)
endif()
set_tests_properties(SkeletonViewGl PROPERTIES ENVIRONMENT "CI=$ENV{CI};QT_QPA_PLATFORM=xcb;${MOTIONCUTS_GL_TEST_ENVIRONMENT}" TIMEOUT 120)

# Renders every view with synthetic data (and 86_01 when the shared data is there) to PNGs:
#   view_snapshots /tmp/motioncuts-views     (run under xvfb-run for the 3D view)
add_executable(motioncuts_view_snapshots view_snapshots.cpp)
target_link_libraries(motioncuts_view_snapshots PRIVATE motioncuts_test_support motioncuts::ui Qt6::Test)
