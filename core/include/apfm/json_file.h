#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace apfm {

/// Reads a small JSON file (scan, room, parameters) into a DOM. Throws apfm::Error:
/// "<path>: line L, column C: <what>" on bad syntax, "<path>: <why>" when the file cannot be
/// read (missing, a folder, unreadable). A UTF-8 byte-order mark is accepted.
nlohmann::json readJsonFile(const std::string& path);

/// Small files (scans, rooms, parameters) are refused above this size rather than risking the
/// machine's memory on a file that is not what it claims to be.
inline constexpr std::size_t kMaxSmallFileBytes = 256u << 20;

/// The whole file as bytes; throws apfm::Error "<path>: no such file", "... is a folder",
/// "... is too large" (over `max_bytes`), ...
std::string readTextFile(const std::string& path, std::size_t max_bytes = kMaxSmallFileBytes);

/// Parses JSON text; `source` names it in errors as readJsonFile does.
nlohmann::json parseJsonText(const std::string& text, const std::string& source);

/// Writes `content` to `path` atomically: a temporary file in the same folder, flushed, then
/// renamed over `path`. On failure nothing is left behind and an existing `path` is intact.
/// Throws apfm::Error naming the path.
void writeFileAtomic(const std::string& path, const std::string& content);

}  // namespace apfm
