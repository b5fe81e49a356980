#pragma once

#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "apfm/run.h"
#include "apfm/solution.h"

namespace apfm {

/// Called while a file loads with the fraction done in [0, 1].
using ProgressFn = std::function<void(double fraction)>;

/// Reads a forces file: the paper's Plotter schema (`forces`, optional `lidar`) or a recording
/// of this project (with `meta` and per-frame keys). Both angle conventions, arrays of any
/// length, any layout. Throws apfm::Error with the file and the place (line and column, or JSON
/// path such as `forces[12].total[3].magnitude`). When `cancel` becomes true the read stops and
/// throws apfm::Error "<path>: cancelled".
Run readForcesFile(const std::string& path, const ProgressFn& progress = {},
                   const std::atomic<bool>* cancel = nullptr);
Run runFromJson(const nlohmann::json& doc, const std::string& source);

/// The whole run as a forces file (with `meta` when the run has one).
nlohmann::json runToJson(const Run& run);
/// One frame as an element of `forces`, and its scan as an element of `lidar` (null when the
/// frame has no scan); `range_max_m` is what a missing return is written as.
nlohmann::json frameToJson(const Frame& frame);
nlohmann::json lidarToJson(const Scan& scan, double range_max_m);
/// Writes runToJson atomically (temporary file, then rename), compact (no indentation).
void writeForcesFile(const std::string& path, const Run& run);
/// The text writeForcesFile writes: runToJson(run).dump() and a newline, byte for byte, written
/// straight from the run (no document in between, about ten times faster).
std::string forcesFileText(const Run& run);
/// Appends frameToJson(frame).dump() / lidarToJson(scan, range_max_m).dump(), byte for byte.
void appendFrameJson(std::string& out, const Frame& frame);
void appendLidarJson(std::string& out, const Scan& scan, double range_max_m);

/// The obstacles as `apfm fields` prints them (center_deg, width_deg, distance, sigma_deg,
/// amplitude, and first_beam, count).
nlohmann::json obstaclesToJson(const std::vector<Obstacle>& obstacles);
/// The frame a solution of `scan` gives: fields, obstacles, safe angle, the scan itself.
Frame frameFromSolution(const Scan& scan, const Solution& solution);
/// A frame's debug values as the files write them: an object of name: number (names sorted).
nlohmann::json debugToJson(const std::vector<std::pair<std::string, double>>& debug);
/// The safe direction of a solution as frameFromSolution gives it its `safe_angle_deg`
/// (degrees, robot frame, tidied: tidyDeg).
double safeAngleDeg(const Solution& solution);

}  // namespace apfm
