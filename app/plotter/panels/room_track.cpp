#include "panels/room_track.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "apfm/angles.h"
#include "panels/room_marks.h"

namespace apfm::plotter {

namespace {

/// FNV-1a over 64-bit words: what a chunk's frames were drawn from, to know when they change.
void mix(std::uint64_t& hash, std::uint64_t word) {
  hash ^= word;
  hash *= 0x100000001b3ULL;
}

void mix(std::uint64_t& hash, double value) { mix(hash, std::bit_cast<std::uint64_t>(value)); }

bool hasArrow(const apfm::Frame& frame, double goal_deg) {
  return frame.pose_world && frame.safe_angle_deg &&
         std::abs(apfm::wrapAngleDeg(*frame.safe_angle_deg - goal_deg)) > 0.5;
}

}  // namespace

bool RoomTrack::startOf(int chunk, QPainterPath::Element& start) const {
  for (int k = chunk - 1; k >= 0; --k) {
    const QPainterPath& before = chunks_[static_cast<std::size_t>(k)].path;
    if (before.elementCount() > 0) {
      start = before.elementAt(before.elementCount() - 1);
      return true;
    }
  }
  return false;
}

void RoomTrack::build(const apfm::Run& run, int first, int end, const QPainterPath::Element* start,
                      QPainterPath& path, QPainterPath& headings, int& points) const {
  path = QPainterPath();
  headings = QPainterPath();
  points = 0;
  // Its exact size: grown by doubling, a chunk's elements would hold up to twice their room for
  // as long as the run is open.
  // (reserve() gives an empty path its implicit first element: started says whether it began.)
  path.reserve(end - first + 1);
  bool started = start != nullptr;
  if (started) path.moveTo(start->x, start->y);
  for (int i = first; i < end; ++i) {
    const apfm::Frame& f = run.frames[static_cast<std::size_t>(i)];
    if (!f.pose_world) continue;
    const QPointF p(f.pose_world->x_m, f.pose_world->y_m);
    if (!started) {
      path.moveTo(p);
      started = true;
    } else {
      path.lineTo(p);
    }
    ++points;
    if (hasArrow(f, goal_deg_)) {
      room_marks::addArrow(headings, p, f.pose_world->yaw_rad + apfm::degToRad(*f.safe_angle_deg),
                           0.22);
    }
  }
  if (!started) path = QPainterPath();  // no pose: no element, not the implicit one
}

void RoomTrack::update(const apfm::Run& run, double goal_deg) {
  if (goal_deg != goal_deg_) {
    goal_deg_ = goal_deg;
    chunks_.clear();
  }
  const int count = static_cast<int>(run.frames.size());
  const int wanted = (count + kChunkFrames - 1) / kChunkFrames;
  chunks_.resize(static_cast<std::size_t>(wanted));
  last_rebuilt_ = 0;
  for (int k = 0; k < wanted; ++k) {
    Chunk& chunk = chunks_[static_cast<std::size_t>(k)];
    const int first = k * kChunkFrames;
    const int end = std::min(count, first + kChunkFrames);
    QPainterPath::Element start{};
    const bool has_start = startOf(k, start);
    std::uint64_t signature = 0xcbf29ce484222325ULL;
    mix(signature, static_cast<std::uint64_t>(end - first));
    if (has_start) {
      mix(signature, start.x);
      mix(signature, start.y);
    }
    for (int i = first; i < end; ++i) {
      const apfm::Frame& f = run.frames[static_cast<std::size_t>(i)];
      if (!f.pose_world) {
        mix(signature, std::uint64_t{1});
        continue;
      }
      mix(signature, f.pose_world->x_m);
      mix(signature, f.pose_world->y_m);
      mix(signature, f.pose_world->yaw_rad);
      mix(signature, f.safe_angle_deg.value_or(NAN));
    }
    // The start is in the signature: a chunk before that ends elsewhere rebuilds this one too.
    if (signature == chunk.signature) continue;
    build(run, first, end, has_start ? &start : nullptr, chunk.path, chunk.headings, chunk.points);
    chunk.signature = signature;
    ++last_rebuilt_;
  }
}

RoomTrack::Drawn RoomTrack::drawnTo(const apfm::Run& run, int last) const {
  Drawn drawn;
  const int chunks = static_cast<int>(chunks_.size());
  const int whole = std::min(chunks, (last + 1) / kChunkFrames);
  const auto take = [&drawn](const Chunk& chunk) {
    drawn.path.append(chunk.path);
    drawn.headings.append(chunk.headings);
    drawn.points += chunk.points;
  };
  for (int k = 0; k < whole; ++k) take(chunks_[static_cast<std::size_t>(k)]);
  const int first = whole * kChunkFrames;
  if (last < first || whole >= chunks) return drawn;
  // The newest frame of a run that is followed ends the last chunk, as built by update().
  if (last + 1 == std::min(static_cast<int>(run.frames.size()), first + kChunkFrames)) {
    take(chunks_[static_cast<std::size_t>(whole)]);
    return drawn;
  }
  QPainterPath::Element start{};
  const bool has_start = startOf(whole, start);
  Chunk partial;
  build(run, first, last + 1, has_start ? &start : nullptr, partial.path, partial.headings,
        partial.points);
  take(partial);
  return drawn;
}

QList<QPainterPath> RoomTrack::wholePath() const {
  QList<QPainterPath> pieces;
  for (const Chunk& chunk : chunks_) pieces.append(chunk.path);
  return pieces;
}

QRectF RoomTrack::piecesBounds(const QList<QPainterPath>& pieces) {
  // A path caches its bounds: chunks shared from frame to frame are measured once.
  QRectF out;
  for (const QPainterPath& piece : pieces) {
    if (piece.elementCount() > 0) out = out.united(piece.controlPointRect());
  }
  return out;
}

}  // namespace apfm::plotter
