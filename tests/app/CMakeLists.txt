find_package(Qt6 REQUIRED COMPONENTS Test)
qt_standard_project_setup()

# apfm_add_qt_test(<name> <source>): one QtTest program on the plotter library, run offscreen
# with its own settings folder so that tests never read or write the user's configuration.
function(apfm_add_qt_test name source)
  add_executable(${name} ${source} test_support.cpp)
  target_link_libraries(${name} PRIVATE apfm_plotter_lib Qt6::Test)
  target_compile_definitions(${name} PRIVATE ${APFM_TEST_DEFINES})
  apfm_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config_${name}"
    TIMEOUT 120)
endfunction()

apfm_add_qt_test(plotter_series_test series_test.cpp)
apfm_add_qt_test(plotter_window_test window_test.cpp)
# Chart context menus, layouts in files, the shortcut list, capped error lines (issues 28, 29).
apfm_add_qt_test(plotter_window_tools_test window_tools_test.cpp)
apfm_add_qt_test(plotter_render_test render_test.cpp)
apfm_add_qt_test(plotter_results_test results_test.cpp)
apfm_add_qt_test(plotter_export_test export_test.cpp)
apfm_add_qt_test(plotter_figure_style_test figure_style_test.cpp)
# The export test runs the programs themselves: the plotter without a display, and the CLI for
# the paper's simulate-then-report pipeline.
target_compile_definitions(plotter_export_test PRIVATE
  APFM_PLOTTER_EXE="$<TARGET_FILE:apfm-plotter>" APFM_CLI_EXE="$<TARGET_FILE:apfm>")
add_dependencies(plotter_export_test apfm-plotter apfm)
apfm_add_qt_test(plotter_live_test live_test.cpp)
apfm_add_qt_test(plotter_room_edit_test room_edit_test.cpp)
apfm_add_qt_test(plotter_analysis_test analysis_test.cpp)
# The panels' drawing off the GUI thread (scrubbing heavy scans, issue 16).
apfm_add_qt_test(plotter_off_thread_test off_thread_test.cpp)
# The room's path and arrows kept in chunks, rebuilt where their frames change (issue 31).
apfm_add_qt_test(plotter_room_track_test room_track_test.cpp)
# The optional values kept for every frame of hours of live frames, 8 bytes each (issue 31).
apfm_add_qt_test(plotter_maybe_double_test maybe_double_test.cpp)
apfm_add_qt_test(plotter_obstacle_table_test obstacle_table_test.cpp)
# The plotter's command line as a table of rows run on the program itself.
apfm_add_qt_test(plotter_cli_test plotter_cli_test.cpp)
target_compile_definitions(plotter_cli_test PRIVATE APFM_PLOTTER_EXE="$<TARGET_FILE:apfm-plotter>")
add_dependencies(plotter_cli_test apfm-plotter)
# ROS 2 bags opened in the window: the fixture writers' sqlite3 bags and the reference writer's
# MCAP bags (the bag_npm_bags fixture writes them first).
apfm_add_qt_test(plotter_bag_test bag_test.cpp)
target_link_libraries(plotter_bag_test PRIVATE apfm_bag_test_fixtures)
target_compile_definitions(plotter_bag_test PRIVATE APFM_NPM_BAGS_DIR="${APFM_NPM_BAGS_DIR}")
set_tests_properties(plotter_bag_test PROPERTIES FIXTURES_REQUIRED bag_npm_bags)
# The figure check (issue 28): what every panel and export draws of real-looking data reads.
apfm_add_qt_test(plotter_figure_check_test figure_check_test.cpp)
target_sources(plotter_figure_check_test PRIVATE figure_check.cpp)
target_link_libraries(plotter_figure_check_test PRIVATE apfm_bag_test_fixtures)
# A running robot: `--connect` against the protocol library's own Foxglove WebSocket server
# (tests/npm/foxglove_test_server.js, with the npm packages of tests/npm) replaying the
# reference writer's bags (the bag_npm_bags fixture).
find_program(APFM_NODE_EXE node)
apfm_add_qt_test(plotter_robot_test robot_test.cpp)
target_compile_definitions(plotter_robot_test PRIVATE
  APFM_PLOTTER_EXE="$<TARGET_FILE:apfm-plotter>" APFM_NODE_EXE="${APFM_NODE_EXE}"
  APFM_NPM_DIR="${APFM_SOURCE_DIR}/tests/npm"
  APFM_TEST_SERVER_JS="${APFM_SOURCE_DIR}/tests/npm/foxglove_test_server.js"
  APFM_NPM_BAGS_DIR="${APFM_NPM_BAGS_DIR}")
add_dependencies(plotter_robot_test apfm-plotter)
set_tests_properties(plotter_robot_test PROPERTIES FIXTURES_REQUIRED bag_npm_bags TIMEOUT 400)
