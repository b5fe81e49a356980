#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "apfm/json_path.h"
#include "apfm/scan.h"

namespace apfm {

/// Scan files (formats.md "Scan file"): degrees in the file, radians in the Scan. `null` reads
/// as NaN; the increment must be non-zero; at least one beam. Throws apfm::Error.
Scan readScanFile(const std::string& path);
Scan scanFromJson(const nlohmann::json& value, const JsonPath& where);
/// No return (NaN, inf, <= 0) is written as `null`.
nlohmann::json scanToJson(const Scan& scan);

}  // namespace apfm
