<?xml version="1.0" encoding="UTF-8"?>
<!-- The kinds of file APFM Plotter opens that shared-mime-info does not name already. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-mcap">
    <comment>MCAP log file (ROS 2 bag)</comment>
    <magic priority="60">
      <match type="string" offset="0" value="\x89MCAP0\r\n"/>
    </magic>
    <glob pattern="*.mcap"/>
  </mime-type>
  <mime-type type="application/x-rosbag2-sqlite3">
    <comment>ROS 2 bag (sqlite3 storage)</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <glob pattern="*.db3"/>
  </mime-type>
  <mime-type type="application/x-sdformat">
    <comment>Gazebo world (SDFormat)</comment>
    <sub-class-of type="application/xml"/>
    <root-XML localName="sdf"/>
    <glob pattern="*.sdf"/>
    <glob pattern="*.world"/>
  </mime-type>
</mime-info>
