#pragma once

#include <string>
#include <string_view>

namespace apfm::bag {

/// The schemas of our MCAP recordings (MCAP_LAYOUT in the README's "Recordings as MCAP"): each
/// ROS 2 type's whole definition as rosbag2 stores it (schema encoding `ros2msg`: the type's own
/// fields, then every type it uses after a line of 80 `=` and `MSG: package/Type`), and the JSON
/// Schema of the room's `foxglove.SceneUpdate`.
extern const std::string_view kLaserScanSchemaName;  ///< "sensor_msgs/msg/LaserScan"
extern const std::string_view kLaserScanDefinition;
extern const std::string_view kFieldsType;  ///< "apfm_msgs/msg/Fields"
/// Layout 2, the one written: `float32[] repulsive`, `attractive`, `total`.
extern const std::string_view kFieldsDefinition;
/// Layout 1, files written before layout 2: the same with `float64[]` fields; still read.
extern const std::string_view kFieldsDefinitionFloat64;
extern const std::string_view kPoseStampedType;  ///< "geometry_msgs/msg/PoseStamped"
extern const std::string_view kPoseStampedDefinition;
extern const std::string_view kSceneUpdateType;  ///< "foxglove.SceneUpdate"
extern const std::string_view kDecisionType;     ///< "apfm.Decision" (JSON, `/apfm/decision`)

/// True when a Fields definition text (a file's schema) holds its fields as float32 (layout 2),
/// false for layout 1 (float64).
bool fieldsAreFloat32(std::string_view definition);

/// The JSON Schema (draft 2020-12) of the SceneUpdate messages we write: the parts of Foxglove's
/// SceneUpdate that draw boxes, cylinders and spheres, every member required as Foxglove reads
/// them.
std::string sceneUpdateJsonSchema();
/// The JSON Schema of the `/apfm/decision` messages (encodeDecision): the frame's stamp, and the
/// velocity command and the debug values (name: number) a method gave, each when it gave them.
std::string decisionJsonSchema();

}  // namespace apfm::bag
