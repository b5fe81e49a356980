# apfm::bag — ROS 2 bags (rosbag2 sqlite3 and MCAP) and our MCAP recordings, on core alone.
# Its heavy dependencies (sqlite3, zstd, lz4, zlib, libdeflate, yaml-cpp) stay private to it.
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
# libdeflate's CRC-32 (carry-less multiplication) is 2.3 times zlib's: a solved bag CRCs 500 MB.
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)

# Reading: storage detection, rosbag2 sqlite3 and metadata.yaml, MCAP, CDR decoding.
set(APFM_BAG_READ_SOURCES
  src/mcap_format.cpp
  src/file_bytes.cpp
  src/cdr_reader.cpp
  src/ros_messages.cpp
  src/message_source.cpp
  src/mcap_reader.cpp
  src/sqlite_bag_reader.cpp
  src/bag_folder.cpp
  src/yaml_depth.cpp
  src/storage.cpp
  src/topic_choice.cpp
  src/bag_run.cpp
  src/mcap_recording.cpp
  src/run_reader.cpp
  src/foxglove_client_protocol.cpp
)
# Writing: the MCAP writer, CDR encoding, our schemas.
set(APFM_BAG_WRITE_SOURCES
  src/cdr_writer.cpp
  src/mcap_chunk.cpp
  src/mcap_writer.cpp
  src/recording_schemas.cpp
  src/recording_messages.cpp
  src/mcap_recording_writer.cpp
  src/recording_file.cpp
)

add_library(apfm_bag STATIC ${APFM_BAG_READ_SOURCES} ${APFM_BAG_WRITE_SOURCES})
add_library(apfm::bag ALIAS apfm_bag)
target_include_directories(apfm_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(apfm_bag PUBLIC apfm_core
                      PRIVATE SQLite::SQLite3 ZLIB::ZLIB yaml-cpp PkgConfig::ZSTD PkgConfig::LZ4
                              PkgConfig::DEFLATE)
# The header record names the library that wrote the file.
target_compile_definitions(apfm_bag PRIVATE APFM_VERSION="${PROJECT_VERSION}")
apfm_set_warnings(apfm_bag)
