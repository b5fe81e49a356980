# The writing half of bag/: MCAP container, CDR and our recording's messages, byte by byte.
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_executable(bag_write_tests
  cdr_writer_test.cpp
  mcap_writer_test.cpp
  mcap_recording_writer_test.cpp
  resolved_recording_test.cpp
)
target_include_directories(bag_write_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
target_link_libraries(bag_write_tests PRIVATE apfm_bag apfm_sim apfm_core ZLIB::ZLIB
                      PkgConfig::ZSTD GTest::gtest_main GTest::gmock)
target_compile_definitions(bag_write_tests PRIVATE ${APFM_TEST_DEFINES}
  APFM_VERSION="${PROJECT_VERSION}")
apfm_set_warnings(bag_write_tests)
gtest_discover_tests(bag_write_tests DISCOVERY_TIMEOUT 60)

# The fixture writers use sqlite3, zstd and yaml-cpp themselves (imported targets are per folder).
find_package(SQLite3 REQUIRED)
find_package(yaml-cpp REQUIRED)

# The fixture writers (CDR messages, rosbag2 sqlite3 files of every db schema), shared by the bag
# tests and the plotter's bag test.
add_library(apfm_bag_test_fixtures STATIC cdr_builder.cpp sqlite_bag_fixture.cpp)
target_include_directories(apfm_bag_test_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apfm_bag_test_fixtures PUBLIC SQLite::SQLite3 PkgConfig::ZSTD)
apfm_set_warnings(apfm_bag_test_fixtures)

add_executable(bag_tests
  cdr_test.cpp
  foxglove_protocol_test.cpp
  sqlite_bags_test.cpp
  rosbag2_samples_test.cpp
  hostile_bags_test.cpp
)
target_link_libraries(bag_tests PRIVATE apfm_bag apfm_bag_test_fixtures GTest::gtest_main
                      yaml-cpp)
target_compile_definitions(bag_tests PRIVATE ${APFM_TEST_DEFINES})
apfm_set_warnings(bag_tests)
gtest_discover_tests(bag_tests DISCOVERY_TIMEOUT 60)

# Bags written by the reference MCAP and CDR packages (tests/npm). The fixture fails, and with
# it these tests, when node or tests/npm/node_modules is missing: they never skip.
add_test(NAME bag_npm_bags
         COMMAND node ${APFM_SOURCE_DIR}/tests/npm/write_test_bags.js ${APFM_NPM_BAGS_DIR})
set_tests_properties(bag_npm_bags PROPERTIES FIXTURES_SETUP bag_npm_bags)
add_executable(bag_npm_tests npm_bags_test.cpp)
target_link_libraries(bag_npm_tests PRIVATE apfm_bag GTest::gtest_main)
target_compile_definitions(bag_npm_tests PRIVATE APFM_NPM_BAGS_DIR="${APFM_NPM_BAGS_DIR}")
apfm_set_warnings(bag_npm_tests)
gtest_discover_tests(bag_npm_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES FIXTURES_REQUIRED bag_npm_bags)
