#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "apfm/large_page_allocator.h"
#include "apfm/scan.h"

namespace apfm {

/// Many scans held compactly: every scan's readings as float32 in a few shared buffers, and per
/// scan its geometry (angle_min, increment, the sensor's range). For scans whose source is
/// float32 (a ROS 2 LaserScan's ranges), so that holding them as floats loses nothing while it
/// halves the memory of a long bag; `scan(i)` widens them back to the doubles a Scan holds,
/// exactly. Copies share the readings (a copy costs the geometry, 40 bytes a scan); a buffer
/// that is shared is never written again: appending to it starts a buffer of the store's own.
///
/// Invariant: scan i's readings are buffers_[buffer][offset, offset + count) for its entry, and
/// entries may be in any order over the buffers (reorder permutes them without moving a
/// reading; append(other) shares other's buffers without copying one).
class ScanStore {
 public:
  /// Makes room for `scans` scans of `readings` readings in all (a hint; never required).
  void reserve(std::size_t scans, std::size_t readings);
  /// Grows in chunks from now on: an append that does not fit the room left starts a buffer of
  /// at least `readings` readings instead of moving the last one to a larger place. For a store
  /// that grows for hours (a live robot's scans), which thus never holds its readings twice
  /// while they move, nor twice the room they need; 0 (the default) grows one buffer.
  void setChunkReadings(std::size_t readings) { chunk_readings_ = readings; }
  /// Adds a scan at the end. Beam i points at `angle_min_rad + i * increment_rad`; a NaN
  /// reading is no return; `range_max_m` is the sensor's range, when the source gives one.
  void append(double angle_min_rad, double increment_rad, std::optional<double> range_max_m,
              std::span<const float> ranges_m);
  /// Adds every scan of `other` at the end, in its order, sharing its readings (nothing is
  /// copied): stores filled on several threads become one.
  void append(const ScanStore& other);
  /// Gives the system back the room reserve() made that no scan filled (a long bag's store is
  /// reserved for every scan at the first one's size, a part of it for each thread that reads).
  void releaseSpare();
  /// Scan i becomes the one that was at `order[i]`; `order` must be a permutation of
  /// 0 .. size() - 1.
  void reorder(const std::vector<std::size_t>& order);

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  /// Scan i (i < size()) as a Scan, its readings widened to double.
  Scan scan(std::size_t i) const;
  /// The same into `out`, whose capacity is kept (no allocation once it is large enough).
  void scanInto(std::size_t i, Scan& out) const;
  /// Bytes held by the readings and the geometry (for benchmarks and documentation).
  std::size_t bytes() const;

 private:
  struct Entry {
    std::size_t offset = 0;
    std::uint32_t count = 0;
    std::uint32_t buffer = 0;  ///< index into buffers_
    double angle_min_rad = 0.0;
    double increment_rad = 0.0;
    double range_max_m = 0.0;  ///< NaN when the source gives none
  };
  std::vector<Entry> entries_;
  using Readings = std::vector<float, LargePageAllocator<float>>;
  /// The buffer appends go to: the last, unless it is shared (then a new one).
  Readings& ownBuffer();
  std::vector<std::shared_ptr<Readings>> buffers_;
  std::size_t chunk_readings_ = 0;
};

}  // namespace apfm
