rosbag2_bagfile_information:
  version: 5
  storage_identifier: mcap
  compression_format: ""
  compression_mode: ""
  relative_file_paths:
    - a.mcap
    - cdr_test_0.mcap
