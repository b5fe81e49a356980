add_library(apfm_core STATIC
  src/angles.cpp
  src/scan.cpp
  src/scan_store.cpp
  src/large_page_allocator.cpp
  src/run.cpp
  src/parameters.cpp
  src/robot_model.cpp
  src/kernel.cpp
  src/kernel_registry.cpp
  src/laplace_kernel.cpp
  src/gaussian_kernel.cpp
  src/sech_kernel.cpp
  src/logistic_kernel.cpp
  src/obstacle_detector.cpp
  src/obstacle_field.cpp
  src/reference_apfm_planner.cpp
  src/apfm_planner.cpp
  src/apf_planner.cpp
  src/planner.cpp
  src/method_registry.cpp
  src/field_method.cpp
  src/obstacle_grid.cpp
  src/dwa_planner.cpp
  src/vfh_planner.cpp
  src/ftg_planner.cpp
  src/external_method.cpp
  src/exec_planner.cpp
  src/cpu_pair.cpp
  src/round_trip_number.cpp
  src/json_file.cpp
  src/atomic_file_writer.cpp
  src/background_flusher.cpp
  src/input_files.cpp
  src/fifo_notice.cpp
  src/quoted.cpp
  src/json_path.cpp
  src/text_position.cpp
  src/scan_file.cpp
  src/parameters_file.cpp
  src/forces_file.cpp
  src/forces_text.cpp
  src/json_text_writer.cpp
  src/run_resolver.cpp
  src/fast_forces_reader.cpp
  src/mapped_json_file.cpp
  src/json_depth.cpp
  src/nearest_name.cpp
)
add_library(apfm::core ALIAS apfm_core)
target_include_directories(apfm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
# simdjson reads bulk forces files (On-Demand); nlohmann-json does everything else.
find_package(simdjson REQUIRED)
# resolveFrames solves a long run's frames on a thread per core.
find_package(Threads REQUIRED)
target_link_libraries(apfm_core PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads
                      PRIVATE simdjson::simdjson)
apfm_set_warnings(apfm_core)
# The AVX2 builds of the hot loops (src/hot_loop.h) must round as the portable build does: GCC
# fuses a * b + c into one FMA instruction wherever the target has it, unless told not to.
target_compile_options(apfm_core PRIVATE -ffp-contract=off)
# `#pragma omp simd` marks the hot loops the vectorizer's cheap -O2 model would leave scalar
# (no OpenMP runtime is involved).
target_compile_options(apfm_core PRIVATE -fopenmp-simd)
