#include "obstacle_grid.h"

#include <algorithm>
#include <cmath>

namespace apfm {

void ObstacleGrid::build(const std::vector<Eigen::Vector2d>& points, double cell_m,
                         double reach_m) {
  cell_m_ = cell_m;
  // A square of 2 * reach about the origin, whole cells; bounded so that a long reach with a
  // small cell cannot ask for a huge table (then the cells grow instead).
  size_ = static_cast<long>(std::ceil(2.0 * reach_m / cell_m_)) + 1;
  constexpr long kMaxSide = 512;
  if (size_ > kMaxSide) {
    cell_m_ = 2.0 * reach_m / static_cast<double>(kMaxSide - 1);
    size_ = kMaxSide;
  }
  origin_ = Eigen::Vector2d(-reach_m, -reach_m);
  const std::size_t cells = static_cast<std::size_t>(size_ * size_);
  start_.assign(cells + 1, 0);
  kept_.clear();
  cell_of_.clear();
  for (const auto& p : points) {
    if (!(p.squaredNorm() <= reach_m * reach_m)) continue;
    const long x = cellOf(p.x() - origin_.x()), y = cellOf(p.y() - origin_.y());
    if (x < 0 || y < 0 || x >= size_ || y >= size_) continue;
    const auto c = static_cast<std::uint32_t>(y * size_ + x);
    kept_.push_back(p);
    cell_of_.push_back(c);
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  sorted_.resize(kept_.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < kept_.size(); ++i) sorted_[fill[cell_of_[i]]++] = kept_[i];
}

double ObstacleGrid::nearestM(const Eigen::Vector2d& q, double cap_m) const {
  double best = cap_m * cap_m;
  forEachNear(q, [&](const Eigen::Vector2d& p) {
    best = std::min(best, (p - q).squaredNorm());
    return true;
  });
  return std::sqrt(best);
}

}  // namespace apfm
