find_package(CLI11 REQUIRED)
add_executable(apfm
  main.cpp
  fields_command.cpp
  inspect_command.cpp
  scan_command.cpp
  import_world_command.cpp
  simulate_command.cpp
  resolve_command.cpp
  generate_command.cpp
  evaluate_command.cpp
  recover_command.cpp
  method_options.cpp
  bench_command.cpp
  bench_fields_command.cpp
  bench_load_command.cpp
  bench_make_file_command.cpp
  bench_make_scans_command.cpp
  bench_raycast_command.cpp
)
target_link_libraries(apfm PRIVATE apfm_eval apfm_sim apfm_bag apfm_core apfm_benchkit CLI11::CLI11)
target_compile_definitions(apfm PRIVATE APFM_VERSION="${PROJECT_VERSION}")
apfm_set_warnings(apfm)
install(TARGETS apfm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
