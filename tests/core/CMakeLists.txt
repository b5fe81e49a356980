add_executable(core_tests
  angles_test.cpp
  scan_test.cpp
  scan_store_test.cpp
  obstacle_detector_test.cpp
  planner_test.cpp
  json_file_test.cpp
  parameters_file_test.cpp
  forces_file_test.cpp
  forces_text_test.cpp
  run_resolver_test.cpp
  block_pipeline_test.cpp
  fast_planner_test.cpp
  fast_forces_reader_test.cpp
  nearest_name_test.cpp
  method_registry_test.cpp
  baselines_test.cpp
  exec_planner_test.cpp
)
target_link_libraries(core_tests PRIVATE apfm_core GTest::gtest_main GTest::gmock)
target_compile_definitions(core_tests PRIVATE ${APFM_TEST_DEFINES})
# The baselines' tests look at their histograms and windows (core/src).
target_include_directories(core_tests PRIVATE ${APFM_SOURCE_DIR}/core/src)
apfm_set_warnings(core_tests)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
