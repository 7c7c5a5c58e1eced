# SPDX-License-Identifier: MIT
# The whole editor is a library (as in Tiled): app/motioncuts/main.cpp only starts it, and the
# GUI tests link this library instead of recompiling app sources. Its rooms:
#   session/  the document the window is a view of: clip, cuts, parameters, ground truth, undo
#   views/    widgets that draw the session (plot, heatmap, skeleton, timeline, segment list)
#   panels/   the parameter and ground-truth panes
#   dialogs/  modal questions and file pickers
#   workers/  background jobs: segmentation, clip reading, export
#   library/  a folder of clips segmented in the background, its behaviours and export
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

add_library(motioncuts_ui STATIC
    metatypes.h metatypes.cpp
    data_paths.h data_paths.cpp
    recent_files.h recent_files.cpp
    editor_actions.h editor_actions.cpp
    main_window.h main_window.cpp

    session/editor_session.h session/editor_session.cpp
    session/cut_state.h session/cut_state.cpp
    session/cut_document.h session/cut_document.cpp
    session/cut_state_command.h session/cut_state_command.cpp
    session/project_file.h session/project_file.cpp
    session/recoverable_session.h
    session/recovery_store.h session/recovery_store.cpp
    session/autosave_timer.h session/autosave_timer.cpp
    session/session_recovery.h session/session_recovery.cpp

    views/segment_overlay.h
    views/segment_palette.h views/segment_palette.cpp
    views/colour_map.h views/colour_map.cpp
    views/heatmap_image.h views/heatmap_image.cpp
    views/similarity_plot.h views/similarity_plot.cpp
    views/msg_heatmap.h views/msg_heatmap.cpp
    views/orbit_camera.h views/orbit_camera.cpp
    views/skeleton_view.h views/skeleton_view.cpp
    views/skeleton_gl_widget.h views/skeleton_gl_widget.cpp
    views/skeleton_scene.h
    views/skeleton_renderer.h views/skeleton_renderer.cpp
    views/skeleton_poses.h views/skeleton_poses.cpp
    views/timeline_widget.h views/timeline_widget.cpp
    views/ruler_ticks.h views/ruler_ticks.cpp
    views/segment_list_model.h views/segment_list_model.cpp
    views/segment_list_view.h views/segment_list_view.cpp
    views/label_delegate.h views/label_delegate.cpp
    views/segment_count_label.h views/segment_count_label.cpp
    views/pane_scroll_area.h views/pane_scroll_area.cpp
    views/cut_handle_drag.h views/cut_handle_drag.cpp
    views/cut_drag_controller.h views/cut_drag_controller.cpp
    views/playback_controller.h views/playback_controller.cpp
    views/transport_bar.h views/transport_bar.cpp
    views/spin_box_focus_guard.h views/spin_box_focus_guard.cpp

    library/library_document.h library/library_document.cpp
    library/library_model.h library/library_model.cpp
    library/library_filter_model.h library/library_filter_model.cpp
    library/behaviour_model.h library/behaviour_model.cpp
    library/library_pane.h library/library_pane.cpp
    library/library_link.h library/library_link.cpp
    library/library_workflow.h library/library_workflow.cpp

    panels/parameter_panel.h panels/parameter_panel.cpp
    panels/ground_truth_panel.h panels/ground_truth_panel.cpp

    dialogs/user_dialogs.h dialogs/user_dialogs.cpp
    dialogs/console_dialogs.h dialogs/console_dialogs.cpp
    dialogs/error_dialog.h dialogs/error_dialog.cpp
    dialogs/export_dialog.h dialogs/export_dialog.cpp
    dialogs/export_folder.h dialogs/export_folder.cpp
    dialogs/recovery_dialog.h dialogs/recovery_dialog.cpp
    dialogs/library_export_dialog.h dialogs/library_export_dialog.cpp

    workers/newest_job.h
    workers/background_pool.h workers/background_pool.cpp
    workers/background_release.h workers/background_release.cpp
    workers/segmentation_output.h
    workers/segmentation_worker.h workers/segmentation_worker.cpp
    workers/clip_load_worker.h workers/clip_load_worker.cpp
    workers/export_request.h
    workers/segment_exporter.h workers/segment_exporter.cpp

    ${PROJECT_SOURCE_DIR}/resources/motioncuts.qrc
    ${PROJECT_SOURCE_DIR}/resources/shaders.qrc)
add_library(motioncuts::ui ALIAS motioncuts_ui)
target_include_directories(motioncuts_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(motioncuts_ui PRIVATE
    MOTIONCUTS_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    MOTIONCUTS_VERSION="${PROJECT_VERSION}")
target_link_libraries(motioncuts_ui
    PUBLIC Qt6::Widgets Qt6::OpenGL Qt6::Concurrent motioncuts::core
    PRIVATE motioncuts::warnings)
