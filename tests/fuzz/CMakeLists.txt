# libFuzzer targets, one per reader. Configure the whole tree with clang for these:
#   CXX=clang++ cmake -S . -B build-fuzz -DAPFM_FUZZ=ON -DAPFM_BUILD_PLOTTER=OFF
# then run e.g. build-fuzz/tests/fuzz/fuzz_scan_file -max_total_time=30 samples/scans
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "APFM_FUZZ=ON needs clang (CXX=clang++)")
endif()

function(apfm_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  apfm_set_warnings(${name})
endfunction()

apfm_add_fuzzer(fuzz_scan_file apfm_core)
apfm_add_fuzzer(fuzz_parameters_file apfm_core)
apfm_add_fuzzer(fuzz_forces_file apfm_core)
apfm_add_fuzzer(fuzz_room_file apfm_sim)
apfm_add_fuzzer(fuzz_journal apfm_sim)
apfm_add_fuzzer(fuzz_mcap_reader apfm_bag)
apfm_add_fuzzer(fuzz_db3_reader apfm_bag)
apfm_add_fuzzer(fuzz_cdr apfm_bag)
apfm_add_fuzzer(fuzz_planner apfm_core)
# The world import loads its SDFormat module with dlopen: building the fuzzer builds the module
# too (apfm_sim depends on it), instrumented like every target of this build.
apfm_add_fuzzer(fuzz_world_import apfm_sim)
# Issue 29: a bag folder's metadata.yaml (beside a FIFO and a link out), an MCAP's chunk indexes
# (repeated, overlapping, anywhere), and a figure style (its reader compiled here with Qt, as
# the plotter is not built with the fuzzers).
apfm_add_fuzzer(fuzz_bag_folder apfm_bag)
target_compile_definitions(fuzz_bag_folder PRIVATE ${APFM_TEST_DEFINES})
apfm_add_fuzzer(fuzz_mcap_chunk_index apfm_bag)
find_package(Qt6 REQUIRED COMPONENTS Gui Widgets)
apfm_add_fuzzer(fuzz_figure_style apfm_core Qt6::Gui Qt6::Widgets)
target_sources(fuzz_figure_style PRIVATE ${APFM_SOURCE_DIR}/app/plotter/figure_style.cpp
               ${APFM_SOURCE_DIR}/app/plotter/theme.cpp)
target_include_directories(fuzz_figure_style PRIVATE ${APFM_SOURCE_DIR}/app/plotter)
