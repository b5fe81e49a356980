#pragma once

#include <string>
#include <vector>

#include "apfm/frame.h"
#include "apfm/scan.h"
#include "run_facts.h"

namespace apfm::plotter {

/// The forces of `frame` as CSV (formats.md, "CSV export"): `angle_deg,repulsive,attractive,total`,
/// one row per angle of any series in ascending order, the angles as the file writes them, a cell
/// empty where a series has no value at that angle, numbers with 17 significant digits so that
/// they read back exactly.
std::string forcesCsv(const apfm::Frame& frame);

/// Several runs' frames shown together (a comparison) as one forces CSV: `angle_deg`, then
/// `repulsive_N,attractive_N,total_N` for run N = 1, 2, ... in the order given; a null frame
/// (no frame of that run matches) leaves its cells empty. Numbers as forcesCsv writes them.
std::string comparisonForcesCsv(const std::vector<const apfm::Frame*>& frames);

/// A run over time (the Series panel's series.csv): `frame,time_s,safe_angle_deg,min_range_m,
/// obstacles,repulsive_peak,clearance_m`, one row per frame, a cell empty where the value is
/// not known (no time, no scan, no room).
std::string seriesCsv(const std::vector<FrameFacts>& facts);

/// The scan as CSV: `angle_deg,range`, one row per beam in beam order; an empty range is a beam
/// with no return.
std::string scanCsv(const apfm::Scan& scan);

}  // namespace apfm::plotter
