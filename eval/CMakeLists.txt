add_library(apfm_eval STATIC
  src/evaluator.cpp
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
apfm_set_warnings(apfm_eval)
