#pragma once

namespace apfm::plotter {

/// A round tick step (1, 2, 2.5 or 5 times a power of ten) that divides `span` into about
/// `count` parts; 1 for an empty or invalid span. Shared by the charts' axes and the room's.
double niceTickInterval(double span, double count = 5.0);

}  // namespace apfm::plotter
