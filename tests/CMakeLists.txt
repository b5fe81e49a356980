find_package(GTest REQUIRED)
include(GoogleTest)

# Fixtures are read in place: tests get the samples and the shared worlds by absolute path.
set(APFM_TEST_DEFINES
  APFM_SAMPLES_DIR="${APFM_SOURCE_DIR}/samples"
  APFM_SHARED_DIR="${APFM_SHARED_DIR}")

add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(sim)
add_subdirectory(eval)
if(APFM_BUILD_PLOTTER)
  add_subdirectory(app)
endif()
if(APFM_FUZZ)
  add_subdirectory(fuzz)
endif()
