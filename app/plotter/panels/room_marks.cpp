#include "panels/room_marks.h"

#include <QPolygonF>
#include <algorithm>
#include <cstdint>
#include <unordered_set>

#include "apfm/angles.h"
#include "frame_series.h"

namespace apfm::plotter::room_marks {

QPen cosmeticPen(const QColor& color, double width_px, Qt::PenStyle style) {
  QPen pen(color, width_px, style);
  pen.setCosmetic(true);
  return pen;
}

void addDot(QPainterPath& path, const QPointF& centre, double r) {
  const double s = r * 0.41421356;  // tan(22.5 deg): the octagon's half side
  path.addPolygon(
      QPolygonF({centre + QPointF(r, -s), centre + QPointF(r, s), centre + QPointF(s, r),
                 centre + QPointF(-s, r), centre + QPointF(-r, s), centre + QPointF(-r, -s),
                 centre + QPointF(-s, -r), centre + QPointF(s, -r)}));
  path.closeSubpath();
}

void addArrow(QPainterPath& path, const QPointF& from, double angle_rad, double length_m) {
  const QPointF tip = from + QPointF(std::cos(angle_rad), std::sin(angle_rad)) * length_m;
  path.moveTo(from);
  path.lineTo(tip);
  const double head = 0.3 * length_m;
  for (double side : {2.6, -2.6}) {
    path.moveTo(tip);
    path.lineTo(tip + QPointF(std::cos(angle_rad + side), std::sin(angle_rad + side)) * head);
  }
}

std::optional<QPointF> touchPoint(const apfm::sim::Room& room, const apfm::Pose2D& pose,
                                  double radius_m) {
  std::optional<QPointF> best;
  double best_gap = INFINITY;
  for (int step = 0; step < 360; step += 2) {
    const double a = apfm::degToRad(step);
    const Eigen::Vector2d rim(pose.x_m + radius_m * std::cos(a), pose.y_m + radius_m * std::sin(a));
    const double gap = room.clearance(rim);
    if (gap < best_gap) {
      best_gap = gap;
      best = QPointF(rim.x(), rim.y());
    }
  }
  return best;
}

QPainterPath trajectoryOf(const apfm::Run& run) {
  QPainterPath path;
  bool first = true;
  for (const apfm::Frame& frame : run.frames) {
    if (!frame.pose_world) continue;
    const QPointF p(frame.pose_world->x_m, frame.pose_world->y_m);
    if (first) {
      path.moveTo(p);
    } else {
      path.lineTo(p);
    }
    first = false;
  }
  return path;
}

QPainterPath returnsMap(const apfm::Run& run, int last, const apfm::Parameters& params,
                        bool params_from_run, int* cells) {
  *cells = 0;
  QPainterPath map;
  if (last < 0) return map;
  const int stride = std::max(1, (last + 1) / kSampledFrames);
  std::unordered_set<std::int64_t> seen;
  apfm::Frame scratch;
  for (int i = last; i >= 0; i -= stride) {
    const apfm::Frame& f = run.frameAt(static_cast<std::size_t>(i), scratch);
    if (!f.pose_world) continue;
    const double range_max = effectiveRangeMax(f, params, params_from_run);
    forEachReturn(f, *f.pose_world, range_max, [&](const QPointF& p) {
      const auto cx = static_cast<std::int64_t>(std::floor(p.x() / kMapCellM));
      const auto cy = static_cast<std::int64_t>(std::floor(p.y() / kMapCellM));
      if (!seen.insert((cx << 32) ^ (cy & 0xffffffff)).second) return;
      map.addRect(QRectF(cx * kMapCellM, cy * kMapCellM, kMapCellM, kMapCellM));
    });
  }
  *cells = static_cast<int>(seen.size());
  return map;
}

QRectF withReturns(QRectF bounds, const apfm::Run& run, int count, const apfm::Parameters& params,
                   bool params_from_run) {
  const int stride = std::max(1, count / kSampledFrames);
  apfm::Frame scratch;
  double left = bounds.left(), right = bounds.right(), top = bounds.top(), bottom = bounds.bottom();
  bool any = !bounds.isNull();
  for (int i = 0; i < count; i += stride) {
    const apfm::Frame& f = run.frameAt(static_cast<std::size_t>(i), scratch);
    if (!f.pose_world || !f.scan) continue;
    const double range_max = effectiveRangeMax(f, params, params_from_run);
    forEachReturn(f, *f.pose_world, range_max, [&](const QPointF& p) {
      if (!any) {
        left = right = p.x();
        top = bottom = p.y();
        any = true;
      }
      left = std::min(left, p.x());
      right = std::max(right, p.x());
      top = std::min(top, p.y());
      bottom = std::max(bottom, p.y());
    });
  }
  return any ? QRectF(QPointF(left, top), QPointF(right, bottom)) : bounds;
}

}  // namespace apfm::plotter::room_marks
