rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  relative_file_paths:
    - ../a.mcap
    - /etc/passwd
    - etc/passwd
    - pipe.mcap
    - a.mcap
    - a.mcap
