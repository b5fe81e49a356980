#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "apfm/json_path.h"
#include "apfm/sim/room.h"

namespace apfm::sim {

/// Room files (formats.md, "Room file"), plus one extension: an obstacle of type "segment"
/// (x1, y1, x2, y2), a wall of no thickness. An unknown key, a non-positive size, an unknown
/// type, a start pose inside an obstacle or outside the walls (or a goal outside them) throw
/// apfm::Error "<file>: <JSON path>: <what>".
Room readRoomFile(const std::string& path);
Room roomFromJson(const nlohmann::json& doc, const JsonPath& where);

/// The room as a room file holds it; roomFromJson(roomToJson(r)) gives r back.
nlohmann::json roomToJson(const Room& room);

/// The checks on the start and goal that every room passes, whatever it was read from; `where`
/// names the document (its "start" and "goal" are the places named in errors).
void validateRoom(const Room& room, const JsonPath& where);

}  // namespace apfm::sim
