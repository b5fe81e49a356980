#pragma once

#include <QColor>
#include <QPainterPath>
#include <QPen>
#include <QPointF>
#include <QRectF>
#include <cmath>
#include <optional>

#include "apfm/parameters.h"
#include "apfm/pose2d.h"
#include "apfm/run.h"
#include "apfm/sim/room.h"

// What the room panel draws of a run, as paths in the world frame (metres, x right, y up): the
// pieces that do not depend on the panel's items, so that they read (and test) on their own.
namespace apfm::plotter::room_marks {

/// At most this many frames are read for the view's bounds and the returns map: a bag's hour is
/// 36,000 scans, and a few hundred spread over it show the same walls.
constexpr int kSampledFrames = 400;
/// The returns map's cell (metres): about a beam's spread at a few metres.
constexpr double kMapCellM = 0.05;

/// A pen of `width_px` screen pixels at any zoom.
QPen cosmeticPen(const QColor& color, double width_px, Qt::PenStyle style = Qt::SolidLine);

/// A dot of radius `r` (metres) as an octagon: at the few pixels a hit is drawn it reads as a
/// circle, and it is a polygon, while an ellipse is four curves to flatten (thousands a frame for
/// a dense scan).
void addDot(QPainterPath& path, const QPointF& centre, double r);

/// An arrow of `length_m` from `from` towards `angle_rad` (world frame), its head 30 % long.
void addArrow(QPainterPath& path, const QPointF& from, double angle_rad, double length_m);

/// The rim point of a disc of `radius_m` at `pose` nearest any shape of `room`: where a robot
/// that collided touched.
std::optional<QPointF> touchPoint(const apfm::sim::Room& room, const apfm::Pose2D& pose,
                                  double radius_m);

/// The path through every pose of `run`, in frame order (empty without poses).
QPainterPath trajectoryOf(const apfm::Run& run);

/// Pose of `frame`, or the origin for files without poses.
inline apfm::Pose2D poseOf(const apfm::Frame& frame) {
  return frame.pose_world.value_or(apfm::Pose2D{});
}

/// Calls `f` with each return of `frame`'s scan (a finite reading within the range) in the world
/// frame at `pose` (metres).
template <typename F>
void forEachReturn(const apfm::Frame& frame, const apfm::Pose2D& pose, double range_max_m, F f) {
  if (!frame.scan) return;
  const apfm::Scan& scan = *frame.scan;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!(std::isfinite(r) && r > 0.0 && r <= range_max_m)) continue;
    const double a = pose.yaw_rad + scan.angleRad(i);
    f(QPointF(pose.x_m + r * std::cos(a), pose.y_m + r * std::sin(a)));
  }
}

/// The returns of frames 0 .. `last` (at most kSampledFrames of them, spread evenly, the last
/// always among them) as kMapCellM cells, each once; `cells` gets their number. The ranges are
/// cleaned as the scan chart cleans them (effectiveRangeMax with `params`).
QPainterPath returnsMap(const apfm::Run& run, int last, const apfm::Parameters& params,
                        bool params_from_run, int* cells);

/// `bounds` grown to hold the returns of the run's first `count` frames (sampled as above): with
/// no room, what the robot saw is the room.
QRectF withReturns(QRectF bounds, const apfm::Run& run, int count, const apfm::Parameters& params,
                   bool params_from_run);

}  // namespace apfm::plotter::room_marks
