add_executable(core_tests
  angles_test.cpp
  fast_planner_test.cpp
  fast_forces_reader_test.cpp
)
target_link_libraries(core_tests PRIVATE apfm_core GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE ${APFM_TEST_DEFINES})
apfm_set_warnings(core_tests)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
