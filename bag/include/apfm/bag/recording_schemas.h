#pragma once

#include <string>
#include <string_view>

namespace apfm::bag {

/// The schemas of our MCAP recordings (MCAP_LAYOUT in the README's "Recordings as MCAP"): each
/// ROS 2 type's whole definition as rosbag2 stores it (schema encoding `ros2msg`: the type's own
/// fields, then every type it uses after a line of 80 `=` and `MSG: package/Type`), and the JSON
/// Schema of the room's `foxglove.SceneUpdate`.
extern const std::string_view kLaserScanType;  ///< "sensor_msgs/msg/LaserScan"
extern const std::string_view kLaserScanDefinition;
extern const std::string_view kFieldsType;  ///< "apfm_msgs/msg/Fields"
extern const std::string_view kFieldsDefinition;
extern const std::string_view kPoseStampedType;  ///< "geometry_msgs/msg/PoseStamped"
extern const std::string_view kPoseStampedDefinition;
extern const std::string_view kSceneUpdateType;  ///< "foxglove.SceneUpdate"

/// The JSON Schema (draft 2020-12) of the SceneUpdate messages we write: the parts of Foxglove's
/// SceneUpdate that draw boxes, cylinders and spheres, every member required as Foxglove reads
/// them.
std::string sceneUpdateJsonSchema();

}  // namespace apfm::bag
