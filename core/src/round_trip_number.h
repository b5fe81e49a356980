#pragma once

#include <string>

namespace apfm {

/// Appends `value` as a JSON number that reads back as exactly `value`, or `null` when it is not
/// finite: the request lines of exec planners, where a 360-beam scan's ranges are most of the
/// line's cost. From 1e-3 to 1e7 (every range, pose and time a run has) it writes the value
/// correctly rounded to 17 significant digits, which always reads back as the same double
/// (DBL_DECIMAL_DIG), trailing zeros dropped ("3.5", "7.0", "0.33333333333333331"): exact 128-bit
/// integer arithmetic, three times faster than a shortest-digits search. Other values are
/// written by nlohmann's shortest round-trip formatter. Not the same characters as
/// nlohmann::json::dump(), the same numbers.
void appendRoundTripNumber(std::string& out, double value);

}  // namespace apfm
