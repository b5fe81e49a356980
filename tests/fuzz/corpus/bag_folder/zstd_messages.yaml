rosbag2_bagfile_information:
  version: 4
  storage_identifier: sqlite3
  compression_format: zstd
  compression_mode: MESSAGE
  relative_file_paths: [a.mcap]
