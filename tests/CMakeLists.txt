find_package(GTest REQUIRED)
include(GoogleTest)

# Fixtures are read in place from the repository's samples/, by absolute path.
set(APFM_TEST_DEFINES
  APFM_SAMPLES_DIR="${APFM_SOURCE_DIR}/samples")

add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(bag)
add_subdirectory(npm)
if(APFM_BUILD_PLOTTER)
  add_subdirectory(app)
endif()
if(APFM_FUZZ)
  add_subdirectory(fuzz)
endif()
