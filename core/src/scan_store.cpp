#include "apfm/scan_store.h"

#include <cmath>
#include <limits>

#include "apfm/error.h"

namespace apfm {

void ScanStore::reserve(std::size_t scans, std::size_t readings) {
  entries_.reserve(scans);
  if (!readings_) readings_ = std::make_shared<Readings>();
  readings_->reserve(readings);
}

void ScanStore::append(double angle_min_rad, double increment_rad,
                       std::optional<double> range_max_m, std::span<const float> ranges_m) {
  if (ranges_m.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw Error("scan: more than 2^32 readings");
  }
  if (!readings_) {
    readings_ = std::make_shared<Readings>();
  } else if (readings_.use_count() > 1) {
    // A copy still reads the shared buffer: it must not see this scan's growth move it.
    readings_ = std::make_shared<Readings>(*readings_);
  }
  Entry e;
  e.offset = readings_->size();
  e.count = static_cast<std::uint32_t>(ranges_m.size());
  e.angle_min_rad = angle_min_rad;
  e.increment_rad = increment_rad;
  e.range_max_m = range_max_m.value_or(std::numeric_limits<double>::quiet_NaN());
  readings_->insert(readings_->end(), ranges_m.begin(), ranges_m.end());
  entries_.push_back(e);
}

void ScanStore::append(const ScanStore& other) {
  if (other.empty()) return;
  if (!readings_) {
    readings_ = std::make_shared<Readings>();
  } else if (readings_.use_count() > 1) {
    readings_ = std::make_shared<Readings>(*readings_);
  }
  // Only the readings other's entries use: a reordered store may hold them anywhere.
  readings_->reserve(readings_->size() + other.readings_->size());
  entries_.reserve(entries_.size() + other.entries_.size());
  for (const Entry& e : other.entries_) {
    Entry moved = e;
    moved.offset = readings_->size();
    const float* from = other.readings_->data() + e.offset;
    readings_->insert(readings_->end(), from, from + e.count);
    entries_.push_back(moved);
  }
}

void ScanStore::reorder(const std::vector<std::size_t>& order) {
  std::vector<Entry> moved;
  moved.reserve(order.size());
  for (std::size_t i : order) moved.push_back(entries_.at(i));
  entries_ = std::move(moved);
}

Scan ScanStore::scan(std::size_t i) const {
  Scan out;
  scanInto(i, out);
  return out;
}

void ScanStore::scanInto(std::size_t i, Scan& out) const {
  const Entry& e = entries_.at(i);
  out.angle_min_rad = e.angle_min_rad;
  out.increment_rad = e.increment_rad;
  out.range_max_m = std::isnan(e.range_max_m) ? std::nullopt : std::optional<double>(e.range_max_m);
  out.ranges_m.resize(e.count);
  const float* from = readings_ ? readings_->data() + e.offset : nullptr;
  for (std::size_t k = 0; k < e.count; ++k) out.ranges_m[k] = from[k];
}

std::size_t ScanStore::bytes() const {
  return entries_.size() * sizeof(Entry) + (readings_ ? readings_->size() * sizeof(float) : 0);
}

}  // namespace apfm
