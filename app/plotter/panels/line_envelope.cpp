#include "panels/line_envelope.h"

#include <algorithm>
#include <array>

namespace apfm::plotter {

QList<QPointF> lineEnvelope(const QList<QPointF>& points, double x_min, double x_max, int buckets) {
  if (buckets < 1 || points.size() <= 2 * static_cast<qsizetype>(buckets) || !(x_max > x_min)) {
    return points;
  }
  const double width = (x_max - x_min) / buckets;
  const auto bucketOf = [&](const QPointF& p) {
    return std::min(buckets - 1, static_cast<int>((p.x() - x_min) / width));
  };
  QList<QPointF> out;
  out.reserve(2 * static_cast<qsizetype>(buckets) + 4);
  const qsizetype n = points.size();
  qsizetype i = 0;
  while (i < n && points[i].x() < x_min) ++i;
  if (i > 0) out.append(points[i - 1]);
  const qsizetype begin = i;
  while (i < n && points[i].x() <= x_max) {
    const int bucket = bucketOf(points[i]);
    qsizetype low = i, high = i, j = i + 1;
    for (; j < n && points[j].x() <= x_max && bucketOf(points[j]) == bucket; ++j) {
      if (points[j].y() < points[low].y()) low = j;
      if (points[j].y() > points[high].y()) high = j;
    }
    // The first and the last point in view too: the line starts and ends where it does.
    std::array<qsizetype, 4> keep{low, high, i == begin ? i : low,
                                  j == n || points[j].x() > x_max ? j - 1 : high};
    std::sort(keep.begin(), keep.end());
    for (qsizetype k = 0; k < 4; ++k) {
      if (k == 0 || keep[k] != keep[k - 1]) out.append(points[keep[k]]);
    }
    i = j;
  }
  if (i < n) out.append(points[i]);
  return out;
}

}  // namespace apfm::plotter
