#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "apfm/frame.h"
#include "apfm/obstacle.h"
#include "apfm/pose2d.h"
#include "apfm/scan.h"
#include "apfm/solution.h"

namespace apfm::bag {

/// The beams a frame's fields are written on: element i of each array is at
/// `angle_min_rad + i * increment_rad`.
struct FieldGrid {
  double angle_min_rad = 0.0;
  double increment_rad = 0.0;
  std::size_t count = 0;
};

/// The grid of a frame's fields: its scan's beams when it has a scan; otherwise the beams of its
/// longest field series, evenly spaced from its first angle to its last (a paper-node file).
FieldGrid fieldGrid(const Frame& frame);
/// `series` on `grid`: each sample lands on the beam at its angle (modulo 360 degrees, within
/// 1e-6 degrees); beams no sample lands on are NaN. A regular frame's series come back whole.
std::vector<double> resampleField(const FieldSeries& series, const FieldGrid& grid);

/// CDR (little endian, XCDR1) of `sensor_msgs/msg/LaserScan` for `scan`, frame `base_scan`,
/// stamped `stamp_ns`: ranges as float32, every reading that is not a return (NaN, inf, <= 0,
/// beyond `range_max_m`) as +inf, range_min 0, no intensities. Into `out` (replaced).
void encodeLaserScan(std::string& out, const Scan& scan, std::uint64_t stamp_ns,
                     double range_max_m);
/// What a Fields message holds of a frame: three fields of `grid.count` values on `grid`
/// (NaN where there is none), the safe angle (radians, robot frame; none: NaN on the wire) and
/// the obstacles.
struct FieldsView {
  FieldGrid grid;
  std::span<const double> repulsive, attractive, total;
  std::optional<double> safe_angle_rad;
  std::span<const Obstacle> obstacles;
};
/// CDR of `apfm_msgs/msg/Fields` for `fields` (frame_id `base_scan`; the fields as float32).
void encodeFields(std::string& out, const FieldsView& fields, std::uint64_t stamp_ns);
/// The same for `frame`: its fields resampled on fieldGrid(frame), its safe angle and obstacles.
void encodeFields(std::string& out, const Frame& frame, std::uint64_t stamp_ns);
/// The same for the frame frameFromSolution(scan, solution) makes, without making it (one
/// value a beam, straight from the solution): byte for byte what encodeFields of that frame is.
void encodeFields(std::string& out, const Scan& scan, const Solution& solution,
                  std::uint64_t stamp_ns);
/// Whether a frame has what a `/apfm/decision` message carries: a velocity command or debug values.
bool hasDecision(const Frame& frame);
/// The JSON text of the frame's `/apfm/decision` message (decisionJsonSchema): `timestamp`
/// {sec, nsec}, `command` {v, w} when it has one, `debug` {name: number} in the frame's order
/// when it has some. Into `out` (replaced).
void encodeDecision(std::string& out, const Frame& frame, std::uint64_t stamp_ns);
/// A `/apfm/decision` message read back: its stamp (ns) and, into `frame`, the command and the
/// debug values (a debug value that is not a number, NaN written as null, is left out). Throws
/// CdrError (ros_messages.h) naming what is wrong when it is not such a message.
std::int64_t decodeDecision(std::string_view text, Frame& frame);
/// CDR of `geometry_msgs/msg/PoseStamped` for `pose_world` (frame_id `world`, z = 0, the yaw as
/// a rotation about z).
void encodePoseStamped(std::string& out, const Pose2D& pose_world, std::uint64_t stamp_ns);

/// The room (as a room file holds it: walls, cylinders, boxes, segments) as the JSON of one
/// `foxglove.SceneUpdate` stamped `stamp_ns`: one entity `room` in frame `world` whose cubes are
/// the walls, boxes and segments and whose cylinders are the cylinders (where they start), and
/// one entity `goal` (a sphere) when the room has a goal. Heights are for the 3D view only.
std::string sceneUpdateJson(const nlohmann::json& room, std::uint64_t stamp_ns);

}  // namespace apfm::bag
