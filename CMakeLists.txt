cmake_minimum_required(VERSION 3.25)
project(apfm_plotter VERSION 0.3.0 DESCRIPTION "Laplace APFM plotter and simulator" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(APFM_WERROR "Treat compiler warnings as errors" OFF)
option(APFM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(APFM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(APFM_BUILD_PLOTTER "Build the Qt desktop program" ON)
option(APFM_BUILD_TESTS "Build the tests" ON)
option(APFM_BUILD_BENCH "Build the benchmarks" ON)
option(APFM_BUILD_PYTHON "Build the Python module (pybind11, for /usr/bin/python3)" ON)

include(GNUInstallDirs)
include(cmake/ApfmWarnings.cmake)

# Sanitizers apply to every target, third-party code compiled here included, so that
# ASan sees every allocation of the process.
if(APFM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Fuzzing instruments every target for coverage; the fuzzers themselves add libFuzzer's main.
if(APFM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(APFM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

find_package(nlohmann_json 3.11 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(core)
add_subdirectory(bag)
add_subdirectory(sim)
add_subdirectory(eval)
# bench/ always: its kit is linked by `apfm bench`; the Google Benchmark suite only with
# APFM_BUILD_BENCH.
add_subdirectory(bench)
add_subdirectory(app)
# The fuzzing build instruments for libFuzzer, which a Python extension cannot load.
if(APFM_BUILD_PYTHON AND NOT APFM_FUZZ)
  add_subdirectory(python)
endif()

if(APFM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY samples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/apfm-plotter/samples)
install(FILES resources/apfm-plotter-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME apfm-plotter.xml)
install(FILES resources/debian/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/apfm-plotter)

# Manual pages from the programs' own --help (tools/make_man.sh), for the package and
# `cmake --install`; not in instrumented builds, whose programs are not installed.
if(APFM_BUILD_PLOTTER AND NOT APFM_SANITIZE AND NOT APFM_FUZZ)
  set(APFM_MAN_DIR ${CMAKE_CURRENT_BINARY_DIR}/man)
  add_custom_command(OUTPUT ${APFM_MAN_DIR}/apfm.1.gz
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_man.sh ${APFM_MAN_DIR} $<TARGET_FILE:apfm>
            $<TARGET_FILE:apfm-plotter> ${PROJECT_VERSION}
    DEPENDS apfm apfm-plotter tools/make_man.sh
    COMMENT "Manual pages from --help")
  add_custom_target(apfm_man ALL DEPENDS ${APFM_MAN_DIR}/apfm.1.gz)
  install(DIRECTORY ${APFM_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
          FILES_MATCHING PATTERN "*.1.gz")
endif()

include(cmake/ApfmPackage.cmake)
