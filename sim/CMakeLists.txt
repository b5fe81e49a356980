add_library(apfm_sim STATIC
  src/shape.cpp
)
add_library(apfm::sim ALIAS apfm_sim)
target_include_directories(apfm_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(apfm_sim PUBLIC apfm_core)
apfm_set_warnings(apfm_sim)
