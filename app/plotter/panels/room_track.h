#pragma once

#include <QList>
#include <QPainterPath>
#include <QRectF>
#include <cstdint>
#include <vector>

#include "apfm/run.h"

namespace apfm::plotter {

/// The room panel's trajectory and heading arrows (world frame, metres) over a run's frames,
/// kept in chunks of kChunkFrames frames. A live robot's run grows by a frame 40 times a second
/// for hours, and the poses of its newest frames are fixed up after they came (the odometry
/// after a scan): rebuilt whole at every frame, the path and arrows of an hour cost the GUI
/// thread more than a display frame. Here a frame costs a check of every chunk against its
/// frames (a hash, no geometry) and the rebuilding of the chunks that changed, the newest
/// mostly; the chunks' paths are shared, never copied, with the items that draw them.
///
/// A heading arrow marks a frame whose safe direction is more than 0.5 degrees off the goal.
/// Invariant: chunk k covers frames [k * kChunkFrames, (k + 1) * kChunkFrames) (the last one
/// fewer) and its path starts at the last pose before it, so the chunks drawn in order are one
/// line.
class RoomTrack {
 public:
  static constexpr int kChunkFrames = 512;

  /// Brings the chunks up to every frame of `run`, arrows off `goal_deg` (degrees).
  void update(const apfm::Run& run, double goal_deg);

  /// What is drawn of frames [0, last]: pieces drawn in order (whole chunks, then the start of
  /// the chunk holding `last`, built here unless `last` ends it).
  struct Drawn {
    QList<QPainterPath> path;      ///< through their poses, one line
    QList<QPainterPath> headings;  ///< their heading arrows
    int points = 0;                ///< the poses among them
  };
  /// Frames [0, last] of the run last updated with.
  Drawn drawnTo(const apfm::Run& run, int last) const;
  /// The path through every pose.
  QList<QPainterPath> wholePath() const;
  /// How many chunks the last update built again (for tests: the unchanged ones are kept).
  int lastRebuilt() const { return last_rebuilt_; }
  /// The whole path's control points' bounds (null without poses).
  QRectF bounds() const { return piecesBounds(wholePath()); }
  /// The control points' bounds of `pieces` (null when they are empty).
  static QRectF piecesBounds(const QList<QPainterPath>& pieces);

 private:
  struct Chunk {
    QPainterPath path;
    QPainterPath headings;
    std::uint64_t signature = 0;  ///< of its frames' poses and safe directions, and its start
    int points = 0;               ///< its frames with a pose
  };

  /// Frames [first, end) of `run` as a path from `start` (when it has one) and their arrows.
  void build(const apfm::Run& run, int first, int end, const QPainterPath::Element* start,
             QPainterPath& path, QPainterPath& headings, int& points) const;
  /// The last pose before frame `first`, if any (as an element of a path).
  bool startOf(int chunk, QPainterPath::Element& start) const;

  std::vector<Chunk> chunks_;
  double goal_deg_ = 0.0;
  int last_rebuilt_ = 0;
};

}  // namespace apfm::plotter
