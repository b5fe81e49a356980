#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "apfm/bench/cpu_stopwatch.h"
#include "apfm/bench/raycast_rooms.h"
#include "apfm/error.h"
#include "apfm/sim/lidar.h"
#include "command.h"

namespace apfm::cli {
namespace {

// Bit for bit: a NaN (no return) equals a NaN, a distance only the very same distance.
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// One side's total: CPU seconds and sweeps so far.
struct Tally {
  double seconds = 0.0;
  std::size_t sweeps = 0;
};

// Sweeps the poses over and over for about 0.1 CPU s, adding to `tally`; a checksum of the
// ranges keeps the work from being optimized away.
template <typename Sweep>
void takeTurn(const std::vector<Pose2D>& poses, Sweep sweep, Tally& tally, double& checksum) {
  const bench::CpuStopwatch watch;
  do {
    for (const Pose2D& pose : poses) {
      const Scan s = sweep(pose);
      checksum += std::isnan(s.ranges_m[0]) ? 0.0 : s.ranges_m[0];
      ++tally.sweeps;
    }
  } while (watch.seconds() < 0.1);
  tally.seconds += watch.seconds();
}

}  // namespace

void addBenchRaycastCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "raycast",
      "Simulated LiDAR sweeps in rooms of N shapes: every beam against every shape (baseline) "
      "and the broad phase (ours); checks they agree bit for bit and prints beams_per_s of each "
      "and the ratio");
  struct Options {
    std::vector<int> shapes = {10, 100};
    double seconds = 1.0;
    std::uint64_t seed = 11;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--shapes", opt->shapes, "Shapes per room, walls included (>= 4), e.g. 10,100")
      ->delimiter(',')
      ->check(CLI::Range(4, 100000));
  cmd->add_option("--seconds", opt->seconds, "CPU seconds per side and room")
      ->check(CLI::Range(0.1, 600.0));
  cmd->add_option("--seed", opt->seed, "Seed of the rooms and poses");
  cmd->callback([opt] {
    const Parameters params;  // the paper's LiDAR: 360 beams, 6 m
    sim::Lidar lidar(params);
    for (const int shapes : opt->shapes) {
      const sim::Room room = bench::makeRaycastRoom(shapes, opt->seed);
      const std::vector<Pose2D> poses = bench::makeRaycastPoses(room, 64, opt->seed);
      if (poses.empty()) throw Error("no free pose in the room of " + std::to_string(shapes));
      std::size_t same = 0, beams = 0;
      for (const Pose2D& pose : poses) {
        const Scan ours = lidar.scan(room, pose), ref = lidar.scanEveryShape(room, pose);
        for (std::size_t i = 0; i < ref.size(); ++i)
          same += sameBits(ours.ranges_m[i], ref.ranges_m[i]);
        beams += ref.size();
      }
      std::printf(
          "room of %d shapes (%.1f m square), %d beams a sweep, %zu poses: "
          "the same range to the bit in %zu of %zu beams\n",
          shapes, room.walls()->width_m, params.lidar_beams, poses.size(), same, beams);
      Tally base, ours;
      double checksum = 0.0;
      // The sides take turns, so that a change in the machine's load falls on both alike.
      while (base.seconds < opt->seconds || ours.seconds < opt->seconds) {
        takeTurn(
            poses, [&](const Pose2D& p) { return lidar.scanEveryShape(room, p); }, base, checksum);
        takeTurn(
            poses, [&](const Pose2D& p) { return lidar.scan(room, p); }, ours, checksum);
      }
      const double per_sweep = params.lidar_beams;
      const double base_rate = per_sweep * static_cast<double>(base.sweeps) / base.seconds;
      const double ours_rate = per_sweep * static_cast<double>(ours.sweeps) / ours.seconds;
      std::printf("  baseline (every beam against every shape): beams_per_s %.0f\n", base_rate);
      std::printf("  ours (broad phase): beams_per_s %.0f\n", ours_rate);
      std::printf("  ratio %.1f  (checksum %.3f)\n", ours_rate / base_rate,
                  std::fmod(checksum, 1.0));
      if (same != beams) {
        throw Error("the broad phase disagrees with testing every shape in the room of " +
                    std::to_string(shapes) + " shapes");
      }
    }
  });
}

}  // namespace apfm::cli
