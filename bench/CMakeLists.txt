# The benchmark kit: what the Google Benchmark suite and `apfm bench` share (synthetic scans,
# the paper-format file generator, the baselines, a stopwatch). It needs no Google Benchmark and
# is always built, since the command line links it.
add_library(apfm_benchkit STATIC
  kit/src/room_scans.cpp
  kit/src/paper_file.cpp
  kit/src/dom_loader.cpp
  kit/src/raycast_rooms.cpp
  kit/src/barn_worlds.cpp
)
target_include_directories(apfm_benchkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/kit/include)
target_link_libraries(apfm_benchkit PUBLIC apfm_core apfm_sim)
apfm_set_warnings(apfm_benchkit)

# The suite: one file per subject; every benchmark is a pair "<case>/baseline" and
# "<case>/ours", and bench_main.cpp prints each pair's ratio after the usual table.
if(APFM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(apfm_bench
    bench_main.cpp
    ratio_reporter.cpp
    fields_bench.cpp
    load_bench.cpp
    raycast_bench.cpp
    exec_request_bench.cpp
  )
  target_link_libraries(apfm_bench PRIVATE apfm_benchkit apfm_sim benchmark::benchmark)
  apfm_set_warnings(apfm_bench)
endif()
