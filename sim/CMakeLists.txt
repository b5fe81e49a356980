find_package(sdformat12 REQUIRED)
find_package(assimp REQUIRED)
find_package(EXPAT REQUIRED)

add_library(apfm_sim STATIC
  src/geometry.cpp
  src/shape.cpp
  src/cylinder.cpp
  src/cylinder_motion.cpp
  src/box.cpp
  src/segment.cpp
  src/polyline.cpp
  src/room.cpp
  src/room_file.cpp
  src/world_importer.cpp
  src/plain_world_reader.cpp
  src/model_uri_resolver.cpp
  src/include_scanner.cpp
  src/room_loader.cpp
  src/world_sample.cpp
  src/beam_broad_phase.cpp
  src/lidar.cpp
  src/footprint.cpp
  src/robot.cpp
  src/navigation_status.cpp
  src/navigator.cpp
  src/recorder.cpp
  src/journal_reader.cpp
  src/journal_file.cpp
  src/claimed_journal.cpp
  src/sdf_module.cpp
)
add_library(apfm::sim ALIAS apfm_sim)
target_include_directories(apfm_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
# Eigen is in the public headers (shapes speak Eigen::Vector2d).
target_link_libraries(apfm_sim PUBLIC apfm_core Eigen3::Eigen PRIVATE apfm_bag ${CMAKE_DL_LIBS})
apfm_set_warnings(apfm_sim)
# The plain world reader (BARN's worlds) parses with expat and composes poses with the same
# ignition-math operations as the SDFormat module: its headers only (templates), so no library
# and no static initialiser of SDFormat's comes into the programs.
target_link_libraries(apfm_sim PRIVATE EXPAT::EXPAT)
target_include_directories(apfm_sim SYSTEM PRIVATE
  $<TARGET_PROPERTY:ignition-math6::ignition-math6,INTERFACE_INCLUDE_DIRECTORIES>)

# The plain reader resolves and scans includes as the module does: the same two sources (std and
# expat only) are compiled into both, as neither links the other.
# SDFormat and Assimp live in a module of their own that apfm_sim loads on the first Gazebo world:
# linked into the programs, libsdformat's static initialisers would cost every start about 35 ms.
add_library(apfm_sdf_world MODULE src/sdf_world_reader.cpp src/model_uri_resolver.cpp
            src/include_scanner.cpp src/mesh_slicer.cpp src/bounded_mesh_files.cpp)
target_include_directories(apfm_sdf_world PRIVATE src)
target_link_libraries(apfm_sdf_world PRIVATE sdformat12::sdformat12 assimp::assimp EXPAT::EXPAT)
set_target_properties(apfm_sdf_world PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                VISIBILITY_INLINES_HIDDEN ON)
apfm_set_warnings(apfm_sdf_world)
add_dependencies(apfm_sim apfm_sdf_world)
file(RELATIVE_PATH APFM_SDF_MODULE_INSTALL_RELATIVE ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/apfm)
target_compile_definitions(apfm_sim PRIVATE
  APFM_SDF_MODULE_BUILD_PATH="$<TARGET_FILE:apfm_sdf_world>"
  APFM_SDF_MODULE_INSTALL_RELATIVE="${APFM_SDF_MODULE_INSTALL_RELATIVE}")
install(TARGETS apfm_sdf_world LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/apfm)
