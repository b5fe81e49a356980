#include "apfm/scan_store.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfm/error.h"

namespace apfm {

ScanStore::Readings& ScanStore::ownBuffer() {
  // A copy of the store (or a store appended to another) still reads a shared buffer: it must
  // not see this store's growth move it, so this store writes a buffer of its own.
  if (buffers_.empty() || buffers_.back().use_count() > 1) {
    buffers_.push_back(std::make_shared<Readings>());
  }
  return *buffers_.back();
}

void ScanStore::reserve(std::size_t scans, std::size_t readings) {
  entries_.reserve(scans);
  Readings& own = ownBuffer();
  own.reserve(own.size() + readings);
}

void ScanStore::append(double angle_min_rad, double increment_rad,
                       std::optional<double> range_max_m, std::span<const float> ranges_m) {
  if (ranges_m.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw Error("scan: more than 2^32 readings");
  }
  Readings* own = &ownBuffer();
  if (chunk_readings_ > 0 && own->size() + ranges_m.size() > own->capacity()) {
    if (!own->empty()) {
      buffers_.push_back(std::make_shared<Readings>());
      own = buffers_.back().get();
    }
    own->reserve(std::max(chunk_readings_, ranges_m.size()));
  }
  Entry e;
  e.offset = own->size();
  e.count = static_cast<std::uint32_t>(ranges_m.size());
  e.buffer = static_cast<std::uint32_t>(buffers_.size() - 1);
  e.angle_min_rad = angle_min_rad;
  e.increment_rad = increment_rad;
  e.range_max_m = range_max_m.value_or(std::numeric_limits<double>::quiet_NaN());
  own->insert(own->end(), ranges_m.begin(), ranges_m.end());
  entries_.push_back(e);
}

void ScanStore::append(const ScanStore& other) {
  if (other.empty()) return;
  const auto first = static_cast<std::uint32_t>(buffers_.size());
  buffers_.insert(buffers_.end(), other.buffers_.begin(), other.buffers_.end());
  entries_.reserve(entries_.size() + other.entries_.size());
  for (Entry e : other.entries_) {
    e.buffer += first;
    entries_.push_back(e);
  }
}

void ScanStore::releaseSpare() {
  for (const auto& b : buffers_) {
    if (b->capacity() * sizeof(float) < LargePageAllocator<float>::kLargeBytes) continue;
    releasePages(b->data() + b->size(), (b->capacity() - b->size()) * sizeof(float));
  }
}

void ScanStore::reorder(const std::vector<std::size_t>& order) {
  // In order already (a recording almost always is): no copy of every entry.
  bool identity = order.size() == entries_.size();
  for (std::size_t k = 0; identity && k < order.size(); ++k) identity = order[k] == k;
  if (identity) return;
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
  const float* from = e.count ? buffers_[e.buffer]->data() + e.offset : nullptr;
  for (std::size_t k = 0; k < e.count; ++k) out.ranges_m[k] = from[k];
}

std::size_t ScanStore::bytes() const {
  std::size_t readings = 0;
  for (const auto& b : buffers_) readings += b->size();
  return entries_.size() * sizeof(Entry) + readings * sizeof(float);
}

}  // namespace apfm
