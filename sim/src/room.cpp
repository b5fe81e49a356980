#include "apfm/sim/room.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "apfm/sim/segment.h"
#include "cylinder_motion.h"

namespace apfm::sim {

void Room::addObstacle(ShapePtr shape) {
  // Appending changes the derived lists at their ends only: a rebuild here made loading a room
  // quadratic in its obstacles.
  obstacles_.push_back(shape);
  all_.push_back(shape);
  if (shape->kind() == ShapeKind::kCylinder) {
    auto cylinder = std::static_pointer_cast<const Cylinder>(shape);
    if (cylinder->moves()) {
      moving_.push_back(std::move(cylinder));
      moving_index_.push_back(obstacles_.size() - 1);
      return;
    }
  }
  static_.push_back(std::move(shape));
}

void Room::replaceObstacle(std::size_t index, ShapePtr shape) {
  obstacles_.at(index) = std::move(shape);
  rebuild();
}

void Room::removeObstacle(std::size_t index) {
  if (index >= obstacles_.size()) throw std::out_of_range("Room::removeObstacle: no such obstacle");
  obstacles_.erase(obstacles_.begin() + static_cast<std::ptrdiff_t>(index));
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
  static_ = wall_shapes_;
  moving_.clear();
  moving_index_.clear();
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const ShapePtr& shape = obstacles_[i];
    if (shape->kind() == ShapeKind::kCylinder) {
      auto cylinder = std::static_pointer_cast<const Cylinder>(shape);
      if (cylinder->moves()) {
        moving_.push_back(std::move(cylinder));
        moving_index_.push_back(i);
        continue;
      }
    }
    static_.push_back(shape);
  }
}

Room Room::at(double time_s) const {
  if (moving_.empty()) return *this;
  Room later = *this;
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    const motion::CylinderState state = motion::stateAt(*moving_[k], walls_, time_s);
    later.obstacles_[moving_index_[k]] =
        std::make_shared<Cylinder>(state.center_m, moving_[k]->radiusM(), state.velocity_mps);
  }
  later.rebuild();
  return later;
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
