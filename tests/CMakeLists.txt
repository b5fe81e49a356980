find_package(GTest REQUIRED)
include(GoogleTest)

# Fixtures are read in place from the repository's samples/, by absolute path.
set(APFM_TEST_DEFINES
  APFM_SAMPLES_DIR="${APFM_SOURCE_DIR}/samples")

# Bags the reference MCAP writer writes (tests/npm/write_test_bags.js, the ctest fixture
# bag_npm_bags of tests/bag), read by the bag tests and the plotter's bag test.
set(APFM_NPM_BAGS_DIR ${CMAKE_CURRENT_BINARY_DIR}/bag/npm_bags)

add_subdirectory(core)
add_subdirectory(bag)
add_subdirectory(cli)
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(npm)
if(TARGET _apfm)
  add_subdirectory(python)
endif()
if(APFM_BUILD_PLOTTER)
  add_subdirectory(app)
endif()
if(APFM_FUZZ)
  add_subdirectory(fuzz)
endif()
