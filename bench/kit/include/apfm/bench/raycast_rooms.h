#pragma once

#include <cstdint>
#include <vector>

#include "apfm/pose2d.h"
#include "apfm/sim/room.h"

namespace apfm::bench {

/// A room of `shapes` shapes in all for LiDAR raycasting: the four walls of a square room and
/// `shapes - 4` cylinders and boxes (half of each, turned any way, 0.1-0.35 m) scattered over
/// it, the room growing with the count so that the clutter stays alike (about one obstacle per
/// 1.4 m²). Deterministic for a seed. shapes >= 4.
sim::Room makeRaycastRoom(int shapes, std::uint64_t seed);

/// `count` sensor poses in the room, clear of every shape by 0.15 m, any heading. Deterministic.
std::vector<Pose2D> makeRaycastPoses(const sim::Room& room, std::size_t count, std::uint64_t seed);

}  // namespace apfm::bench
