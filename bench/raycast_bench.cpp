// Simulated LiDAR: every beam against every shape (baseline) against the broad phase (ours), one
// 360-beam sweep per iteration, cycling through 64 poses in rooms of 10 and 100 shapes.
#include <benchmark/benchmark.h>

#include "apfm/bench/raycast_rooms.h"
#include "apfm/sim/lidar.h"

namespace apfm::bench {
namespace {

void run(benchmark::State& state, int shapes, bool ours) {
  const sim::Room room = makeRaycastRoom(shapes, 11);
  const std::vector<Pose2D> poses = makeRaycastPoses(room, 64, 11);
  const Parameters params;
  sim::Lidar lidar(params);
  std::size_t k = 0;
  for (auto _ : state) {
    const Scan scan = ours ? lidar.scan(room, poses[k]) : lidar.scanEveryShape(room, poses[k]);
    benchmark::DoNotOptimize(scan.ranges_m.data());
    k = k + 1 == poses.size() ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations() * params.lidar_beams);  // beams
}

void registerAll() {
  for (int shapes : {10, 100}) {
    const std::string base = "raycast_" + std::to_string(shapes) + "_shapes";
    benchmark::RegisterBenchmark((base + "/baseline").c_str(),
                                 [shapes](benchmark::State& s) { run(s, shapes, false); });
    benchmark::RegisterBenchmark((base + "/ours").c_str(),
                                 [shapes](benchmark::State& s) { run(s, shapes, true); });
  }
}

const bool registered = (registerAll(), true);

}  // namespace
}  // namespace apfm::bench
