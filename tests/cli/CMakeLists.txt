add_executable(cli_tests cli_test.cpp kill_test.cpp bad_input_test.cpp usage_test.cpp
                         journal_test.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock)
target_compile_definitions(cli_tests PRIVATE ${APFM_TEST_DEFINES} APFM_CLI="$<TARGET_FILE:apfm>")
add_dependencies(cli_tests apfm)
apfm_set_warnings(cli_tests)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
