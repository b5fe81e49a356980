find_package(sdformat12 REQUIRED)

add_library(apfm_sim STATIC
  src/geometry.cpp
  src/shape.cpp
  src/cylinder.cpp
  src/cylinder_motion.cpp
  src/box.cpp
  src/segment.cpp
  src/room.cpp
  src/room_file.cpp
  src/world_importer.cpp
  src/room_loader.cpp
  src/beam_broad_phase.cpp
  src/lidar.cpp
  src/robot.cpp
  src/navigation_status.cpp
  src/navigator.cpp
  src/recorder.cpp
  src/journal_reader.cpp
)
add_library(apfm::sim ALIAS apfm_sim)
target_include_directories(apfm_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
# Eigen is in the public headers (shapes speak Eigen::Vector2d); SDFormat stays inside.
target_link_libraries(apfm_sim PUBLIC apfm_core Eigen3::Eigen PRIVATE sdformat12::sdformat12)
apfm_set_warnings(apfm_sim)
