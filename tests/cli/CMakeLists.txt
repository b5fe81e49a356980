# The fault injector of the checked-write tests (LD_PRELOAD): fails write() or fsync() for the
# files of one folder; the plotter's export tests use it too.
add_library(apfm_write_fault_shim SHARED write_fault_shim.cpp)
target_link_libraries(apfm_write_fault_shim PRIVATE ${CMAKE_DL_LIBS})
apfm_set_warnings(apfm_write_fault_shim)

add_executable(cli_tests cli_runner.cpp cli_test.cpp kill_test.cpp bad_input_test.cpp write_fault_test.cpp
  worlds_cli_test.cpp usage_test.cpp journal_test.cpp hostile_cli_test.cpp methods_cli_test.cpp)
# apfm_core for the method registry: methods_cli_test runs every method it lists.
target_link_libraries(cli_tests PRIVATE apfm_core nlohmann_json::nlohmann_json GTest::gtest_main
                      GTest::gmock)
target_compile_definitions(cli_tests PRIVATE ${APFM_TEST_DEFINES} APFM_CLI="$<TARGET_FILE:apfm>"
                           APFM_FAULT_SHIM="$<TARGET_FILE:apfm_write_fault_shim>")
add_dependencies(cli_tests apfm apfm_write_fault_shim)
if(TARGET apfm_bench)
  # methods_cli_test: the fields benchmark lists the registry's methods.
  target_compile_definitions(cli_tests PRIVATE APFM_BENCH_EXE="$<TARGET_FILE:apfm_bench>")
  add_dependencies(cli_tests apfm_bench)
endif()
if(TARGET apfm-plotter)
  # Not a dependency: building the CLI tests need not build the plotter; a whole build has both.
  target_compile_definitions(cli_tests PRIVATE APFM_PLOTTER="$<TARGET_FILE:apfm-plotter>")
endif()
apfm_set_warnings(cli_tests)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
