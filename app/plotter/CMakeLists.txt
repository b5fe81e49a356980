find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts Svg Concurrent WebSockets)
qt_standard_project_setup()

# Everything but main() lives in a library so that the QtTest programs link the very code the
# program runs instead of compiling it a second time.
add_library(apfm_plotter_lib STATIC
  main_window.cpp
  run_model.cpp
  run_loader.cpp
  run_status_labels.cpp
  steady_size.cpp
  bag_context.cpp
  frame_series.cpp
  frame_matching.cpp
  run_facts.cpp
  run_summary.cpp
  timeline_widget.cpp
  theme.cpp
  figure_style.cpp
  figure_style_dialog.cpp
  recent_files.cpp
  scrub_bench.cpp
  paint_watcher.cpp
  plotter_command_line.cpp
  signal_quitter.cpp
  background_pool.cpp
  panels/panel.cpp
  panels/chart_panel.cpp
  panels/chart_interaction.cpp
  panels/chart_context_menu.cpp
  error_line.cpp
  window_layout.cpp
  shortcuts_dialog.cpp
  panels/panel_table.cpp
  panels/series_panel.cpp
  panels/line_envelope.cpp
  panels/marker_images.cpp
  panels/marker_path_item.cpp
  panels/off_thread_painter.cpp
  panels/off_thread_path_item.cpp
  panels/off_thread_series_item.cpp
  panels/chart_legend.cpp
  panels/nice_ticks.cpp
  panels/scan_panel.cpp
  panels/forces_panel.cpp
  panels/room_marks.cpp
  panels/room_track.cpp
  panels/room_panel.cpp
  panels/room_view.cpp
  panels/room_read_out.cpp
  panels/room_edit_tool.cpp
  panels/room_drawing.cpp
  panels/frame_details_panel.cpp
  panels/obstacle_table_model.cpp
  results/results_window.cpp
  results/results_charts.cpp
  results/runs_filter_model.cpp
  export/frame_list.cpp
  export/csv_tables.cpp
  export/export_options.cpp
  figure_writer.cpp
  export/plot_renderer.cpp
  export/report_text.cpp
  run_outcome.cpp
  export/report_writer.cpp
  export/export_command.cpp
  live/live_session.cpp
  live/live_controls.cpp
  live/recovery_bar.cpp
  live/live_controller.cpp
  live/model_folders_dialog.cpp
  live/what_if.cpp
  live/changed_frames_strip.cpp
  live/robot_connection.cpp
  live/robot_recording.cpp
  live/robot_record_command.cpp
  live/robot_bench.cpp
  live/robot_connect_dialog.cpp
  live/robot_controller.cpp
  room_editor.cpp
  room_edit_command.cpp
  panels/parameters_panel.cpp
  ${APFM_SOURCE_DIR}/resources/apfm_plotter.qrc
)
add_library(apfm::plotter_lib ALIAS apfm_plotter_lib)
target_include_directories(apfm_plotter_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apfm_plotter_lib
  PUBLIC Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::Concurrent Qt6::WebSockets apfm_eval apfm_sim apfm_bag apfm_core)
target_compile_definitions(apfm_plotter_lib PUBLIC APFM_VERSION="${PROJECT_VERSION}"
  PRIVATE APFM_SOURCE_SAMPLES_DIR="${APFM_SOURCE_DIR}/samples")
set_target_properties(apfm_plotter_lib PROPERTIES AUTORCC ON)
apfm_set_warnings(apfm_plotter_lib)

qt_add_executable(apfm-plotter main.cpp)
target_link_libraries(apfm-plotter PRIVATE apfm_plotter_lib)
apfm_set_warnings(apfm-plotter)

install(TARGETS apfm-plotter RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${APFM_SOURCE_DIR}/resources/apfm-plotter.desktop
  DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${APFM_SOURCE_DIR}/resources/icons/apfm-plotter.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
