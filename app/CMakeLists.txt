add_subdirectory(apfm)
if(APFM_BUILD_PLOTTER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plotter/CMakeLists.txt)
  add_subdirectory(plotter)
endif()
