# SPDX-License-Identifier: MIT
# The whole editor is a library (as in Tiled): app/motioncuts/main.cpp only starts it, and the
# GUI tests link this library instead of recompiling app sources.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# View widgets (similarity plot, MSG heatmap, skeleton playback) belong to the views engineer;
# they are listed here so there is one library, and views.cmake may add their resources.
set(MOTIONCUTS_UI_VIEW_SOURCES
    segment_overlay.h
    segment_palette.h segment_palette.cpp
    colour_map.h colour_map.cpp
    heatmap_image.h heatmap_image.cpp
    similarity_plot.h similarity_plot.cpp
    msg_heatmap.h msg_heatmap.cpp
    orbit_camera.h orbit_camera.cpp
    skeleton_view.h skeleton_view.cpp)
set(MOTIONCUTS_UI_VIEW_FILES "")
foreach(file IN LISTS MOTIONCUTS_UI_VIEW_SOURCES)
  # Tolerate a view file that has not landed yet, so the editor half can still configure.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
    list(APPEND MOTIONCUTS_UI_VIEW_FILES ${file})
  endif()
endforeach()

add_library(motioncuts_ui STATIC
    ${MOTIONCUTS_UI_VIEW_FILES}
    metatypes.h metatypes.cpp
    segmentation_output.h
    segmentation_worker.h segmentation_worker.cpp
    clip_load_worker.h clip_load_worker.cpp
    cut_document.h cut_document.cpp
    cut_state.h
    cut_state_command.h cut_state_command.cpp
    move_cut_command.h move_cut_command.cpp
    cut_drag_controller.h cut_drag_controller.cpp
    segment_count_label.h segment_count_label.cpp
    spin_box_focus_guard.h spin_box_focus_guard.cpp
    pane_scroll_area.h pane_scroll_area.cpp
    add_cut_command.h add_cut_command.cpp
    remove_cut_command.h remove_cut_command.cpp
    merge_segments_command.h merge_segments_command.cpp
    rename_segment_command.h rename_segment_command.cpp
    replace_cuts_command.h replace_cuts_command.cpp
    playback_controller.h playback_controller.cpp
    timeline_widget.h timeline_widget.cpp
    parameter_panel.h parameter_panel.cpp
    segment_list_model.h segment_list_model.cpp
    segment_list_view.h segment_list_view.cpp
    ground_truth_panel.h ground_truth_panel.cpp
    export_request.h
    segment_exporter.h segment_exporter.cpp
    export_dialog.h export_dialog.cpp
    export_folder.h export_folder.cpp
    project_file.h project_file.cpp
    recent_files.h recent_files.cpp
    error_dialog.h error_dialog.cpp
    user_dialogs.h user_dialogs.cpp
    console_dialogs.h console_dialogs.cpp
    data_paths.h data_paths.cpp
    screenshot_runner.h screenshot_runner.cpp
    response_benchmark.h response_benchmark.cpp
    main_window.h main_window.cpp
    ${PROJECT_SOURCE_DIR}/resources/motioncuts.qrc)
add_library(motioncuts::ui ALIAS motioncuts_ui)
target_include_directories(motioncuts_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(motioncuts_ui PRIVATE
    MOTIONCUTS_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    MOTIONCUTS_VERSION="${PROJECT_VERSION}")
target_link_libraries(motioncuts_ui
    PUBLIC Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent motioncuts::core
    PRIVATE motioncuts::warnings)

include(views.cmake OPTIONAL)

# Crash recovery (issue 15): the recovery store, the autosave timer and the start-up dialog.
target_sources(motioncuts_ui PRIVATE
    session/recoverable_session.h
    session/recovery_store.h session/recovery_store.cpp
    session/autosave_timer.h session/autosave_timer.cpp
    dialogs/recovery_dialog.h dialogs/recovery_dialog.cpp)
