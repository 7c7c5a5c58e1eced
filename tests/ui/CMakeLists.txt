# SPDX-License-Identifier: MIT
# GUI tests. They link motioncuts::ui (never app sources) and run one QApplication per
# binary, so each binary is one CTest test (gtest discovery would need a display at build time).
# Tests that create the main window (its skeleton view is OpenGL) run under xvfb-run; the
# rest use the offscreen platform.
find_package(Qt6 REQUIRED COMPONENTS Test)
find_program(MOTIONCUTS_XVFB_RUN xvfb-run)

function(motioncuts_add_ui_test name)
  cmake_parse_arguments(ARG "NEEDS_DISPLAY" "" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} qt_test_main.cpp)
  target_link_libraries(${name} PRIVATE motioncuts::ui Qt6::Test GTest::gtest motioncuts_test_support)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  if(ARG_NEEDS_DISPLAY)
    if(MOTIONCUTS_XVFB_RUN)
      add_test(NAME ${name} COMMAND ${MOTIONCUTS_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${name}>)
      if(MOTIONCUTS_GL_TEST_ENVIRONMENT)
        set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "${MOTIONCUTS_GL_TEST_ENVIRONMENT}")
      endif()
    else()
      # Without xvfb-run the test says so and skips (exit 77), or fails under CI=true.
      add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E env MOTIONCUTS_NO_XVFB=1 $<TARGET_FILE:${name}>)
      set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
  else()
    add_test(NAME ${name} COMMAND $<TARGET_FILE:${name}>)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "CI=$ENV{CI}")
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 LABELS ui)
endfunction()

# Tests mirror ui/: session/, views/, panels/, dialogs/, workers/; the window's own at the top.
motioncuts_add_ui_test(ui_cut_state_command_test SOURCES session/cut_state_command_test.cpp)
motioncuts_add_ui_test(ui_editor_session_test SOURCES session/editor_session_test.cpp)
motioncuts_add_ui_test(ui_project_file_test SOURCES session/project_file_test.cpp)
motioncuts_add_ui_test(ui_segment_list_model_test SOURCES views/segment_list_model_test.cpp)
motioncuts_add_ui_test(ui_cut_drag_controller_test NEEDS_DISPLAY SOURCES views/cut_drag_controller_test.cpp)
motioncuts_add_ui_test(ui_segment_count_label_test NEEDS_DISPLAY SOURCES views/segment_count_label_test.cpp)
motioncuts_add_ui_test(ui_spin_box_focus_guard_test NEEDS_DISPLAY SOURCES views/spin_box_focus_guard_test.cpp)
motioncuts_add_ui_test(ui_parameter_panel_test NEEDS_DISPLAY SOURCES panels/parameter_panel_test.cpp)
motioncuts_add_ui_test(ui_export_dialog_test NEEDS_DISPLAY SOURCES dialogs/export_dialog_test.cpp)
motioncuts_add_ui_test(ui_segmentation_worker_test SOURCES workers/segmentation_worker_test.cpp)
motioncuts_add_ui_test(ui_clip_load_worker_test SOURCES workers/clip_load_worker_test.cpp)
motioncuts_add_ui_test(ui_segment_exporter_test SOURCES workers/segment_exporter_test.cpp)
motioncuts_add_ui_test(ui_background_release_test SOURCES workers/background_release_test.cpp)
motioncuts_add_ui_test(ui_main_window_test NEEDS_DISPLAY SOURCES main_window_test.cpp)
motioncuts_add_ui_test(ui_main_window_size_test NEEDS_DISPLAY SOURCES main_window_size_test.cpp)

# Crash recovery. The store test starts recovery_store_helper, a second process that opens or
# claims a slot and waits to be killed, so orphans and lock contention are real.
add_executable(recovery_store_helper session/recovery_store_helper.cpp)
target_link_libraries(recovery_store_helper PRIVATE motioncuts::ui motioncuts::warnings)
motioncuts_add_ui_test(ui_recovery_store_test SOURCES session/recovery_store_test.cpp)
target_compile_definitions(ui_recovery_store_test PRIVATE
    MOTIONCUTS_RECOVERY_HELPER="$<TARGET_FILE:recovery_store_helper>")
add_dependencies(ui_recovery_store_test recovery_store_helper)
motioncuts_add_ui_test(ui_autosave_timer_test SOURCES session/autosave_timer_test.cpp)
motioncuts_add_ui_test(ui_recovery_dialog_test SOURCES dialogs/recovery_dialog_test.cpp)

add_subdirectory(views)

# Crash recovery end to end: editing_session_child edits the demo clip with real key presses
# and is killed with SIGKILL; the test restores its session in a new window.
add_executable(editing_session_child session/editing_session_child.cpp)
target_link_libraries(editing_session_child PRIVATE motioncuts::ui Qt6::Test motioncuts::warnings)
target_include_directories(editing_session_child PRIVATE ${PROJECT_SOURCE_DIR})
motioncuts_add_ui_test(ui_session_recovery_test NEEDS_DISPLAY SOURCES session/session_recovery_test.cpp)
target_compile_definitions(ui_session_recovery_test PRIVATE
    MOTIONCUTS_EDITING_CHILD="$<TARGET_FILE:editing_session_child>")
add_dependencies(ui_session_recovery_test editing_session_child)

# The clip library: the document without a window, then the pane driven as a user does.
motioncuts_add_ui_test(ui_library_document_test SOURCES library/library_document_test.cpp)
motioncuts_add_ui_test(ui_library_pane_test NEEDS_DISPLAY SOURCES library/library_pane_test.cpp)

# The seeded GUI soak (issue 15): MOTIONCUTS_SOAK_SEED / MOTIONCUTS_SOAK_ACTIONS; the long
# run is tests/soak/run_long_soak.sh.
motioncuts_add_ui_test(ui_gui_soak_test NEEDS_DISPLAY SOURCES soak/gui_soak_test.cpp)
