#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "apfm/json_path.h"
#include "apfm/sim/room.h"

namespace apfm::sim {

/// Bounds a room file is read within: more obstacles than any scene of this simulator (the
/// list is read in linear time, but a million shapes already cost each scan its broad phase),
/// and speeds past which a moving cylinder's bounces cannot be timed in doubles.
inline constexpr std::size_t kMaxRoomObstacles = 1'000'000;
inline constexpr double kMaxObstacleSpeedMps = 1e3;

/// Room files (formats.md, "Room file"), plus two extensions: an obstacle of type "segment"
/// (x1, y1, x2, y2), a wall of no thickness; and optional "vx", "vy" (m/s, world frame, 0 by
/// default) on a cylinder, which makes it a moving obstacle (Room says how it moves; it must lie
/// inside the walls). An unknown key, a non-positive size, an unknown type, a start pose inside
/// an obstacle or outside the walls (or a goal outside them) throw apfm::Error
/// "<file>: <JSON path>: <what>".
Room readRoomFile(const std::string& path);
Room roomFromJson(const nlohmann::json& doc, const JsonPath& where);

/// The room as a room file holds it; roomFromJson(roomToJson(r)) gives r back. A cylinder's
/// "vx", "vy" are written only when non-zero, so static rooms write what they always did.
nlohmann::json roomToJson(const Room& room);

/// The checks on the start and goal that every room passes, whatever it was read from; `where`
/// names the document (its "start" and "goal" are the places named in errors).
void validateRoom(const Room& room, const JsonPath& where);

}  // namespace apfm::sim
