#include "panels/room_track.h"

#include <QPainterPath>
#include <QTest>
#include <cmath>
#include <random>
#include <vector>

#include "apfm/angles.h"
#include "apfm/run.h"
#include "panels/room_marks.h"

namespace apfm::plotter {

class RoomTrackTest : public QObject {
  Q_OBJECT

 private slots:
  void piecesAreTheWholeRebuild();
  void aFrameAddedOrAPoseFixedRebuildsOnlyItsChunks();
  void aNewGoalRebuildsEveryChunk();
};

namespace {

/// A run of `count` frames: some without a pose (scans before the first odometry), safe
/// directions off the goal now and then.
apfm::Run randomRun(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> step(-0.05, 0.05);
  apfm::Run run;
  double x = 3.0, y = -2.0;
  for (int i = 0; i < count; ++i) {
    apfm::Frame f;
    x += step(random);
    y += step(random);
    if (i >= 5 && i % 97 != 13) f.pose_world = apfm::Pose2D{x, y, 0.01 * i};
    if (i % 3 != 0) f.safe_angle_deg = i % 5 == 0 ? 0.2 : 40.0 * std::sin(0.1 * i);
    run.frames.push_back(f);
  }
  return run;
}

/// The poses of frames [0, last] in order, as the panel drew them when it rebuilt the path.
std::vector<QPointF> posesTo(const apfm::Run& run, int last) {
  std::vector<QPointF> out;
  for (int i = 0; i <= last; ++i) {
    const auto& pose = run.frames[static_cast<std::size_t>(i)].pose_world;
    if (pose) out.emplace_back(pose->x_m, pose->y_m);
  }
  return out;
}

/// The pieces' points as one line: each piece starts where the one before ended.
std::vector<QPointF> pointsOf(const QList<QPainterPath>& pieces) {
  std::vector<QPointF> out;
  for (const QPainterPath& piece : pieces) {
    for (int e = 0; e < piece.elementCount(); ++e) {
      const QPointF p = piece.elementAt(e);
      if (e == 0 && !out.empty() && out.back() == p) continue;
      out.push_back(p);
    }
  }
  return out;
}

/// The arrows of frames [0, last] built frame by frame, as one path.
QPainterPath arrowsTo(const apfm::Run& run, int last, double goal_deg) {
  QPainterPath path;
  for (int i = 0; i <= last; ++i) {
    const apfm::Frame& f = run.frames[static_cast<std::size_t>(i)];
    if (!f.pose_world || !f.safe_angle_deg ||
        std::abs(apfm::wrapAngleDeg(*f.safe_angle_deg - goal_deg)) <= 0.5) {
      continue;
    }
    room_marks::addArrow(path, QPointF(f.pose_world->x_m, f.pose_world->y_m),
                         f.pose_world->yaw_rad + apfm::degToRad(*f.safe_angle_deg), 0.22);
  }
  return path;
}

QPainterPath joined(const QList<QPainterPath>& pieces) {
  QPainterPath out;
  for (const QPainterPath& piece : pieces) out.addPath(piece);
  return out;
}

/// Empty when `track` draws frames [0, last] of `run` as a rebuild from scratch would.
QString differenceAt(const RoomTrack& track, const apfm::Run& run, int last, double goal_deg) {
  const RoomTrack::Drawn pieces = track.drawnTo(run, last);
  const int points = pieces.points;
  const std::vector<QPointF> drawn = pointsOf(pieces.path);
  const std::vector<QPointF> wanted = posesTo(run, last);
  if (drawn != wanted) {
    return QStringLiteral("path to %1: %2 points, not %3")
        .arg(last)
        .arg(drawn.size())
        .arg(wanted.size());
  }
  if (points != static_cast<int>(wanted.size())) {
    return QStringLiteral("path to %1 counts %2 points").arg(last).arg(points);
  }
  const QPainterPath arrows = joined(pieces.headings);
  const QPainterPath reference = arrowsTo(run, last, goal_deg);
  if (arrows.elementCount() != reference.elementCount()) {
    return QStringLiteral("arrows to %1: %2 elements, not %3")
        .arg(last)
        .arg(arrows.elementCount())
        .arg(reference.elementCount());
  }
  for (int e = 0; e < arrows.elementCount(); ++e) {
    if (arrows.elementAt(e) != reference.elementAt(e) ||
        arrows.elementAt(e).type != reference.elementAt(e).type) {
      return QStringLiteral("arrows to %1 differ at element %2").arg(last).arg(e);
    }
  }
  return {};
}

}  // namespace

void RoomTrackTest::piecesAreTheWholeRebuild() {
  const apfm::Run run = randomRun(1700, 7);
  RoomTrack track;
  track.update(run, 0.0);
  for (int last : {0, 4, 5, 6, 100, 510, 511, 512, 513, 1023, 1024, 1500, 1699}) {
    const QString difference = differenceAt(track, run, last, 0.0);
    QVERIFY2(difference.isEmpty(), qPrintable(difference));
  }
  QCOMPARE(pointsOf(track.wholePath()), posesTo(run, 1699));
  // The bounds hold every pose (within the rounding of top + height).
  const QRectF bounds = track.bounds().adjusted(-1e-9, -1e-9, 1e-9, 1e-9);
  for (const QPointF& p : posesTo(run, 1699)) QVERIFY(bounds.contains(p));
  // A run without poses draws nothing.
  apfm::Run bare;
  bare.frames.resize(600);
  RoomTrack none;
  none.update(bare, 0.0);
  QVERIFY(none.bounds().isNull());
  const RoomTrack::Drawn nothing = none.drawnTo(bare, 599);
  QCOMPARE(pointsOf(nothing.path).size(), std::size_t{0});
  QCOMPARE(nothing.points, 0);
}

void RoomTrackTest::aFrameAddedOrAPoseFixedRebuildsOnlyItsChunks() {
  apfm::Run grown = randomRun(1536, 11);  // three whole chunks
  const apfm::Run extra = randomRun(1600, 12);
  RoomTrack track;
  track.update(grown, 0.0);
  QCOMPARE(track.lastRebuilt(), 3);
  // Nothing changed: nothing built.
  track.update(grown, 0.0);
  QCOMPARE(track.lastRebuilt(), 0);
  // A frame more: its new chunk only.
  grown.frames.push_back(extra.frames[1536]);
  track.update(grown, 0.0);
  QCOMPARE(track.lastRebuilt(), 1);
  QString difference = differenceAt(track, grown, 1536, 0.0);
  QVERIFY2(difference.isEmpty(), qPrintable(difference));
  // The odometry after the newest scans fixes their poses: the newest chunk again.
  grown.frames[1536].pose_world = apfm::Pose2D{9.0, 9.0, 1.0};
  track.update(grown, 0.0);
  QCOMPARE(track.lastRebuilt(), 1);
  // A pose fixed in the middle of the first chunk: that chunk only (its end is where it was).
  grown.frames[200].pose_world = apfm::Pose2D{-5.0, 4.0, 0.3};
  track.update(grown, 0.0);
  QCOMPARE(track.lastRebuilt(), 1);
  // The last pose of a chunk: that chunk and the next, which starts there.
  grown.frames[1023].pose_world = apfm::Pose2D{1.0, 1.0, 0.0};
  track.update(grown, 0.0);
  QCOMPARE(track.lastRebuilt(), 2);
  for (int last : {199, 200, 1022, 1023, 1024, 1536}) {
    difference = differenceAt(track, grown, last, 0.0);
    QVERIFY2(difference.isEmpty(), qPrintable(difference));
  }
  // A safe direction solved again turns an arrow on.
  grown.frames[900].safe_angle_deg = 70.0;
  track.update(grown, 0.0);
  QCOMPARE(track.lastRebuilt(), 1);
  difference = differenceAt(track, grown, 1536, 0.0);
  QVERIFY2(difference.isEmpty(), qPrintable(difference));
  // A shorter run (another file): drawn as its own.
  apfm::Run shorter = randomRun(300, 13);
  track.update(shorter, 0.0);
  difference = differenceAt(track, shorter, 299, 0.0);
  QVERIFY2(difference.isEmpty(), qPrintable(difference));
  QCOMPARE(pointsOf(track.wholePath()), posesTo(shorter, 299));
}

void RoomTrackTest::aNewGoalRebuildsEveryChunk() {
  const apfm::Run run = randomRun(1100, 17);
  RoomTrack track;
  track.update(run, 0.0);
  track.update(run, 40.0);
  QCOMPARE(track.lastRebuilt(), 3);
  const QString difference = differenceAt(track, run, 1099, 40.0);
  QVERIFY2(difference.isEmpty(), qPrintable(difference));
}

}  // namespace apfm::plotter

QTEST_GUILESS_MAIN(apfm::plotter::RoomTrackTest)
#include "room_track_test.moc"
