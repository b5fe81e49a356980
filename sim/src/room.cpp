#include "apfm/sim/room.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfm/sim/segment.h"

namespace apfm::sim {

void Room::addObstacle(ShapePtr shape) {
  obstacles_.push_back(std::move(shape));
  rebuild();
}

void Room::setWalls(std::optional<RoomWalls> walls) {
  walls_ = walls;
  wall_shapes_.clear();
  if (walls_) {
    const double hx = walls_->width_m / 2.0;
    const double hy = walls_->height_m / 2.0;
    const Eigen::Vector2d c0(-hx, -hy), c1(hx, -hy), c2(hx, hy), c3(-hx, hy);
    wall_shapes_ = {std::make_shared<Segment>(c0, c1), std::make_shared<Segment>(c1, c2),
                    std::make_shared<Segment>(c2, c3), std::make_shared<Segment>(c3, c0)};
  }
  rebuild();
}

void Room::rebuild() {
  all_ = wall_shapes_;
  all_.insert(all_.end(), obstacles_.begin(), obstacles_.end());
}

bool Room::insideWalls(const Eigen::Vector2d& point) const {
  if (!walls_) return true;
  return std::abs(point.x()) < walls_->width_m / 2.0 &&
         std::abs(point.y()) < walls_->height_m / 2.0;
}

double Room::clearance(const Eigen::Vector2d& point) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& shape : all_) best = std::min(best, shape->distanceTo(point));
  return best;
}

}  // namespace apfm::sim
