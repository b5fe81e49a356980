#pragma once

#include <string>

#include "apfm/frame.h"
#include "apfm/scan.h"

/// The forces of `frame` as CSV (formats.md, "CSV export"): `angle_deg,repulsive,attractive,total`,
/// one row per angle of any series in ascending order, the angles as the file writes them, a cell
/// empty where a series has no value at that angle, numbers with 17 significant digits so that
/// they read back exactly.
std::string forcesCsv(const apfm::Frame& frame);

/// The scan as CSV: `angle_deg,range`, one row per beam in beam order; an empty range is a beam
/// with no return.
std::string scanCsv(const apfm::Scan& scan);
