# The protocol files are compiled in, so that `--benchmark barn` needs no data folder.
file(GLOB APFM_BENCHMARK_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/samples/benchmarks/*.json)
list(SORT APFM_BENCHMARK_FILES)
set(APFM_BENCHMARK_ENTRIES "")
foreach(file ${APFM_BENCHMARK_FILES})
  get_filename_component(name ${file} NAME_WE)
  file(READ ${file} text)
  string(APPEND APFM_BENCHMARK_ENTRIES "      {\"${name}\", R\"apfm_json(${text})apfm_json\"},\n")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${APFM_BENCHMARK_FILES})
configure_file(src/builtin_benchmarks.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_benchmarks.cpp
               @ONLY)

add_library(apfm_eval STATIC
  src/benchmark.cpp
  src/benchmark_replay.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_benchmarks.cpp
  src/evaluator.cpp
  src/npy_array.cpp
  src/results_csv.cpp
  src/room_generator.cpp
  src/run_metrics.cpp
  src/statistics.cpp
  src/summary.cpp
)
add_library(apfm::eval ALIAS apfm_eval)
target_include_directories(apfm_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(apfm_eval PUBLIC apfm_sim apfm_core)
find_package(Threads REQUIRED)
target_link_libraries(apfm_eval PRIVATE Threads::Threads)
# Boost.Math (header only) for the Student-t quantile of the mean score's interval.
find_package(Boost REQUIRED)
target_link_libraries(apfm_eval PRIVATE Boost::headers)
apfm_set_warnings(apfm_eval)
