#include "frame_series.h"

#include <algorithm>
#include <cmath>

#include "apfm/angles.h"
#include "apfm/kernel.h"
#include "apfm/obstacle_detector.h"
#include "apfm/run_resolver.h"
#include "apfm/solution.h"

namespace apfm::plotter {

namespace {

void sortByAngle(QList<QPointF>& points) {
  const auto byX = [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); };
  // The paper's node writes -179..180 (already sorted); only 0..359 files need the sort.
  if (!std::is_sorted(points.begin(), points.end(), byX)) {
    std::stable_sort(points.begin(), points.end(), byX);
  }
}

double maxOf(const QList<QPointF>& points, double start) {
  for (const QPointF& p : points) {
    if (std::isfinite(p.y())) start = std::max(start, p.y());
  }
  return start;
}

void appendInterval(QList<QPointF>& out, double from_deg, double to_deg) {
  out.append(QPointF(std::max(from_deg, -180.0), std::min(to_deg, 180.0)));
}

/// A run of beams is shaded over its whole width (each beam covers half a step either side).
QList<QPointF> obstacleIntervals(const std::vector<apfm::Obstacle>& obstacles) {
  QList<QPointF> out;
  for (const apfm::Obstacle& obstacle : obstacles) {
    const double centre_deg = apfm::radToDeg(obstacle.center_rad);
    const double half_deg = 0.5 * apfm::radToDeg(obstacle.width_rad);
    const double from = centre_deg - half_deg;
    const double to = centre_deg + half_deg;
    if (from < -180.0) {
      appendInterval(out, from + 360.0, 180.0);
      appendInterval(out, -180.0, to);
    } else if (to > 180.0) {
      appendInterval(out, from, 180.0);
      appendInterval(out, -180.0, to - 360.0);
    } else {
      appendInterval(out, from, to);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
  return out;
}

}  // namespace

QList<QPointF> fieldPoints(const apfm::FieldSeries& field) {
  QList<QPointF> points;
  points.reserve(static_cast<qsizetype>(field.size()));
  for (const apfm::FieldSample& sample : field) {
    points.append(QPointF(apfm::wrapAngleDeg(sample.angle_deg), sample.magnitude));
  }
  sortByAngle(points);
  return points;
}

double effectiveRangeMax(const apfm::Frame& frame, const apfm::Parameters& params,
                         bool params_from_run) {
  if (!params_from_run && frame.scan && frame.scan->range_max_m) return *frame.scan->range_max_m;
  return params.range_max;
}

FrameSeries makeFrameSeries(const apfm::Frame& frame, const apfm::Parameters& params) {
  FrameSeries out;
  out.repulsive = fieldPoints(frame.repulsive);
  out.attractive = fieldPoints(frame.attractive);
  out.total = fieldPoints(frame.total);
  out.max_magnitude = maxOf(out.total, maxOf(out.attractive, maxOf(out.repulsive, 0.0)));

  if (frame.scan) {
    const apfm::Scan& scan = *frame.scan;
    out.ranges_m.reserve(static_cast<qsizetype>(scan.size()));
    for (std::size_t i = 0; i < scan.size(); ++i) {
      out.ranges_m.append(
          QPointF(apfm::radToDeg(apfm::wrapAngle(scan.angleRad(i))), scan.ranges_m[i]));
    }
    sortByAngle(out.ranges_m);
  }

  if (frame.obstacles) {
    out.obstacles = *frame.obstacles;
    out.obstacles_from_file = true;
  } else if (frame.scan && frame.scan->size() > 0 && frame.scan->increment_rad != 0.0) {
    const double range_max = effectiveRangeMax(frame, params, false);
    apfm::Parameters used = params;
    used.range_max = range_max;
    out.obstacles = apfm::detectObstacles(*frame.scan,
                                          apfm::cleanRanges(frame.scan->ranges_m, range_max), used);
    try {
      const apfm::Kernel& kernel = apfm::kernelByName(params.kernel);
      for (apfm::Obstacle& obstacle : out.obstacles) {
        obstacle.amplitude = apfm::obstacleAmplitude(range_max, obstacle.distance_m, kernel);
      }
    } catch (const std::exception&) {
      // An unknown kernel leaves the amplitudes at 0: the rest of the frame is still worth showing.
    }
  }
  out.obstacle_intervals_deg = obstacleIntervals(out.obstacles);

  out.safe_angle_deg = apfm::recordedSafeAngleDeg(frame, params.goal_deg);
  out.safe_angle_from_file = frame.safe_angle_deg.has_value();
  return out;
}

FrameSeries shownFrameSeries(const apfm::Frame& frame, const apfm::Parameters& params,
                             const apfm::Planner* planner) {
  if (!frame.scan || !frame.total.empty() || !planner) return makeFrameSeries(frame, params);
  apfm::Solution solution;
  FrameSeries series = makeFrameSeries(apfm::resolveFrame(frame, *planner, solution), params);
  // Solved here from the scan, not read: the details must not say "from the file".
  series.obstacles_from_file = false;
  return series;
}

}  // namespace apfm::plotter
