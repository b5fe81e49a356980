#include "apfm/bag/recording_schemas.h"

#include <nlohmann/json.hpp>

namespace apfm::bag {

const std::string_view kLaserScanSchemaName = "sensor_msgs/msg/LaserScan";
const std::string_view kFieldsType = "apfm_msgs/msg/Fields";
const std::string_view kPoseStampedType = "geometry_msgs/msg/PoseStamped";
const std::string_view kSceneUpdateType = "foxglove.SceneUpdate";
const std::string_view kDecisionType = "apfm.Decision";

// The dependency blocks, each opened by the separator rosbag2 writes between them.
#define APFM_MSG_SEPARATOR \
  "================================================================================\n"
#define APFM_HEADER_DEPENDENCIES         \
  APFM_MSG_SEPARATOR                     \
  "MSG: std_msgs/Header\n"               \
  "builtin_interfaces/Time stamp\n"      \
  "string frame_id\n" APFM_MSG_SEPARATOR \
  "MSG: builtin_interfaces/Time\n"       \
  "int32 sec\n"                          \
  "uint32 nanosec\n"

const std::string_view kLaserScanDefinition =
    "# One planar LiDAR sweep; beam i points at angle_min + i * angle_increment (rad).\n"
    "std_msgs/Header header\n"
    "float32 angle_min        # rad\n"
    "float32 angle_max        # rad\n"
    "float32 angle_increment  # rad\n"
    "float32 time_increment   # s between beams\n"
    "float32 scan_time        # s between sweeps\n"
    "float32 range_min        # m\n"
    "float32 range_max        # m\n"
    "float32[] ranges         # m; +inf: no return\n"
    "float32[] intensities\n" APFM_HEADER_DEPENDENCIES;

// The Fields layout: the three fields as float32 (layout 2; 7 significant digits, which is what
// a plot or a table shows, and half the bytes that zstd cannot shrink). Layout 1 (files written
// before) held them as float64; readers tell the two apart by the schema the file carries.
#define APFM_FIELDS_DEFINITION(FIELD_TYPE)                                            \
  "std_msgs/Header header\n"                                                          \
  "float64 angle_min          # rad, robot frame, of element 0 of each field array\n" \
  "float64 angle_increment    # rad\n" FIELD_TYPE "[] repulsive\n" FIELD_TYPE         \
  "[] attractive\n" FIELD_TYPE                                                        \
  "[] total\n"                                                                        \
  "float64 safe_angle         # rad, robot frame\n"                                   \
  "apfm_msgs/Obstacle[] obstacles\n" APFM_MSG_SEPARATOR                               \
  "MSG: apfm_msgs/Obstacle\n"                                                         \
  "float64 center             # rad\n"                                                \
  "float64 width              # rad\n"                                                \
  "float64 distance           # m\n"                                                  \
  "float64 sigma              # rad\n"                                                \
  "float64 amplitude\n"                                                               \
  "uint32 first_beam\n"                                                               \
  "uint32 count\n" APFM_HEADER_DEPENDENCIES

const std::string_view kFieldsDefinition = APFM_FIELDS_DEFINITION("float32");
const std::string_view kFieldsDefinitionFloat64 = APFM_FIELDS_DEFINITION("float64");

#undef APFM_FIELDS_DEFINITION

bool fieldsAreFloat32(std::string_view definition) {
  return definition.find("\nfloat32[] repulsive\n") != std::string_view::npos;
}

const std::string_view kPoseStampedDefinition =
    "# A pose in the header's frame.\n"
    "std_msgs/Header header\n"
    "geometry_msgs/Pose pose\n" APFM_HEADER_DEPENDENCIES APFM_MSG_SEPARATOR
    "MSG: geometry_msgs/Pose\n"
    "geometry_msgs/Point position\n"
    "geometry_msgs/Quaternion orientation\n" APFM_MSG_SEPARATOR
    "MSG: geometry_msgs/Point\n"
    "float64 x\n"
    "float64 y\n"
    "float64 z\n" APFM_MSG_SEPARATOR
    "MSG: geometry_msgs/Quaternion\n"
    "float64 x 0\n"
    "float64 y 0\n"
    "float64 z 0\n"
    "float64 w 1\n";

#undef APFM_HEADER_DEPENDENCIES
#undef APFM_MSG_SEPARATOR

namespace {

using nlohmann::ordered_json;

ordered_json object(ordered_json properties) {
  ordered_json required = ordered_json::array();
  for (const auto& [name, value] : properties.items()) required.push_back(name);
  return {{"type", "object"}, {"properties", std::move(properties)}, {"required", required}};
}

ordered_json number() { return {{"type", "number"}}; }
ordered_json integer() { return {{"type", "integer"}, {"minimum", 0}}; }
ordered_json arrayOf(ordered_json items) {
  return {{"type", "array"}, {"items", std::move(items)}};
}

}  // namespace

std::string sceneUpdateJsonSchema() {
  const ordered_json vector3 = object({{"x", number()}, {"y", number()}, {"z", number()}});
  const ordered_json quaternion =
      object({{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}});
  const ordered_json pose = object({{"position", vector3}, {"orientation", quaternion}});
  const ordered_json color =
      object({{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}});
  const ordered_json time = object({{"sec", integer()}, {"nsec", integer()}});
  const ordered_json cube = object({{"pose", pose}, {"size", vector3}, {"color", color}});
  const ordered_json cylinder = object({{"pose", pose},
                                        {"size", vector3},
                                        {"bottom_scale", number()},
                                        {"top_scale", number()},
                                        {"color", color}});
  // Kinds of primitive we never write: arrays whose items the schema leaves open.
  const ordered_json unused = arrayOf(ordered_json::object());
  ordered_json entity =
      object({{"timestamp", time},
              {"frame_id", {{"type", "string"}}},
              {"id", {{"type", "string"}}},
              {"lifetime", time},
              {"frame_locked", {{"type", "boolean"}}},
              {"metadata",
               arrayOf(object({{"key", {{"type", "string"}}}, {"value", {{"type", "string"}}}}))},
              {"arrows", unused},
              {"cubes", arrayOf(cube)},
              {"spheres", arrayOf(cube)},
              {"cylinders", arrayOf(cylinder)},
              {"lines", unused},
              {"triangles", unused},
              {"texts", unused},
              {"models", unused}});
  ordered_json deletion =
      object({{"timestamp", time}, {"type", integer()}, {"id", {{"type", "string"}}}});
  ordered_json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                         {"title", "foxglove.SceneUpdate"},
                         {"description", "Entities to add to or remove from a 3D scene"}};
  const ordered_json body =
      object({{"deletions", arrayOf(deletion)}, {"entities", arrayOf(entity)}});
  for (const auto& [key, value] : body.items()) schema[key] = value;
  return schema.dump();
}

std::string decisionJsonSchema() {
  const ordered_json time = object({{"sec", integer()}, {"nsec", integer()}});
  ordered_json schema = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"title", "apfm.Decision"},
      {"description", "A method's velocity command (m/s, rad/s) and debug values at one frame"},
      {"type", "object"},
      {"properties",
       {{"timestamp", time},
        {"command", object({{"v", number()}, {"w", number()}})},
        {"debug", {{"type", "object"}, {"additionalProperties", number()}}}}},
      {"required", {"timestamp"}}};
  return schema.dump();
}

}  // namespace apfm::bag
