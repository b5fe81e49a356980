#pragma once

#include <QList>
#include <QPointF>

namespace apfm::plotter {

/// The points of a line (in increasing x) as a line chart `buckets` pixels wide draws them:
/// between x_min and x_max, per bucket of (x_max - x_min) / buckets its lowest and its highest
/// point, in x order, with the first and the last point in that range, and beyond each end only
/// the point nearest to it (so that the line still leaves the plot): at most 2 * `buckets` + 4
/// points. A line of at most 2 * `buckets` points comes back unchanged. Qt Charts keeps
/// a stroked outline of every point of a line series (about 230 bytes a point): 8 MB for each
/// line over an hour-long bag's 36,000 frames, of which a chart shows a few hundred pixels.
QList<QPointF> lineEnvelope(const QList<QPointF>& points, double x_min, double x_max, int buckets);

}  // namespace apfm::plotter
