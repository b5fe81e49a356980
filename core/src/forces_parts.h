#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apfm/json_path.h"
#include "apfm/obstacle.h"
#include "apfm/pose2d.h"
#include "apfm/recording_bounds.h"
#include "apfm/run.h"
#include "apfm/scan.h"

namespace apfm {

// The pieces of the forces file reader that both readers share (forces_file.cpp holds them): the
// DOM reader uses them on the whole document, the fast reader on the small parts it hands to
// nlohmann (meta, poses, obstacles), so every rule lives in one place.

Pose2D readPose(const nlohmann::json& value, const JsonPath& where);
std::vector<Obstacle> readObstacles(const nlohmann::json& value, const JsonPath& where);
RecordingMeta readMeta(const nlohmann::json& value, const JsonPath& where,
                       std::vector<std::string>& warnings);
/// `meta.start_time_ns` of a meta object (see Run::start_time_ns), read as an exact integer (a
/// double would round a stamp of ~1.7e18 ns by up to 256 ns); none when it is absent.
std::optional<std::int64_t> readStartTime(const nlohmann::json& meta, const JsonPath& where);

/// A `lidar` element's samples as a Scan: the spacing from the first and last angles (degrees),
/// a warning when the angles are not evenly spaced; fails at `samples_path` when all angles are
/// the same. No samples give a Scan without ranges.
Scan scanFromSamples(std::vector<double> angles_deg, std::vector<double> ranges_m,
                     std::optional<double> range_max, const JsonPath& samples_path,
                     std::vector<std::string>& warnings);

/// The warning for a `lidar` array whose length differs from `forces`'.
std::string lidarCountWarning(const std::string& source, std::size_t scans, std::size_t frames);

}  // namespace apfm
