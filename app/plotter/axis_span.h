#pragma once

#include <algorithm>
#include <cmath>

namespace apfm::plotter {

/// Axis ends a figure style may give (either sign): beyond them labels and tick arithmetic lose
/// meaning.
inline constexpr double kMaxAxisValue = 1e12;
/// The least span of an axis relative to its ends' magnitude: a narrower one has a tick step
/// that does not advance the value it is added to (an ulp-wide span hung the plotter).
inline constexpr double kMinRelativeSpan = 1e-9;

/// Whether [min, max] can be drawn: finite, min < max, and the span at least kMinRelativeSpan
/// of max(|min|, |max|).
inline bool usableSpan(double min, double max) {
  if (!std::isfinite(min) || !std::isfinite(max) || !(max > min)) return false;
  return max - min >= kMinRelativeSpan * std::max(std::abs(min), std::abs(max));
}

}  // namespace apfm::plotter
