add_subdirectory(apfm)
if(APFM_BUILD_PLOTTER)
  add_subdirectory(plotter)
endif()
