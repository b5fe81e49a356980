add_executable(sim_tests
  shapes_test.cpp
  room_file_test.cpp
  world_importer_test.cpp
  lidar_test.cpp
  navigator_test.cpp
  recorder_test.cpp
  journal_file_test.cpp
  paper_figures_test.cpp
  dynamic_obstacles_test.cpp
  beam_broad_phase_test.cpp
  footprint_test.cpp
  gazebo_world_test.cpp
  polyline_test.cpp
  plain_world_test.cpp
  exec_method_test.cpp
  redecide_test.cpp
)
# sim/src: the plain world reader is checked against the SDFormat module it stands in for.
target_include_directories(sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core
                                             ${APFM_SOURCE_DIR}/sim/src)
target_link_libraries(sim_tests PRIVATE apfm_sim apfm_core apfm_benchkit GTest::gtest_main
                                        GTest::gmock)
target_compile_definitions(sim_tests PRIVATE ${APFM_TEST_DEFINES}
  APFM_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
apfm_set_warnings(sim_tests)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
