# The writing half of bag/: MCAP container, CDR and our recording's messages, byte by byte.
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_executable(bag_write_tests
  cdr_writer_test.cpp
  mcap_writer_test.cpp
  mcap_recording_writer_test.cpp
)
target_include_directories(bag_write_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
target_link_libraries(bag_write_tests PRIVATE apfm_bag apfm_sim apfm_core ZLIB::ZLIB
                      PkgConfig::ZSTD GTest::gtest_main GTest::gmock)
target_compile_definitions(bag_write_tests PRIVATE ${APFM_TEST_DEFINES}
  APFM_VERSION="${PROJECT_VERSION}")
apfm_set_warnings(bag_write_tests)
gtest_discover_tests(bag_write_tests DISCOVERY_TIMEOUT 60)
