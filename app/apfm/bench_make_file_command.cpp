#include <iostream>

#include "apfm/bench/paper_file.h"
#include "apfm/error.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/recorder.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/room_loader.h"
#include "command.h"

namespace apfm::cli {
namespace {

struct MakeFileOptions {
  std::string out;
  std::size_t scans = 300;
  std::uint64_t seed = 1;
  std::size_t beams = 360;
  double fov_deg = 360.0;
  std::string ranges = "rooms";
  std::string room;
  double noise_m = 0.0;
};

/// `--room`: the navigation loop in that room with the asked LiDAR, recorded as `apfm simulate`
/// records it; returns the number of frames.
std::size_t writeSimulatedRun(const MakeFileOptions& opt) {
  Parameters params;
  params.lidar_beams = static_cast<int>(opt.beams);
  const bool full_circle = opt.fov_deg >= 360.0;
  params.lidar_increment_deg = full_circle ? 360.0 / static_cast<double>(opt.beams)
                                           : opt.fov_deg / static_cast<double>(opt.beams - 1);
  params.lidar_angle_min_deg = full_circle ? -180.0 + params.lidar_increment_deg : -opt.fov_deg / 2;
  params.lidar_noise_sigma = opt.noise_m;
  params.seed = opt.seed;
  params.validate();
  std::vector<std::string> warnings;
  const sim::Room room = sim::loadRoom(opt.room, params, std::string(), &warnings);
  for (const auto& w : warnings) std::cerr << "apfm: warning: " << w << '\n';
  sim::Navigator navigator(room, params);
  navigator.run();
  sim::Recorder recorder(params, sim::roomToJson(room));
  for (const Frame& frame : navigator.frames()) recorder.addFrame(frame);
  recorder.finish(std::string(sim::statusName(navigator.status())), navigator.pose());
  recorder.write(opt.out);
  return navigator.frames().size();
}

}  // namespace

void addBenchMakeFileCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "make-file",
      "Write a forces file in the paper's node format (synthetic rooms, pretty-printed with four "
      "spaces); 300 scans give the 53 MB file of the loading benchmark. --beams, --fov and "
      "--ranges uniform make the heavy scans of the scrubbing benchmark; --room records a run "
      "of the simulator instead");
  auto opt = std::make_shared<MakeFileOptions>();
  cmd->add_option("out", opt->out, "File to write")->required();
  cmd->add_option("--scans", opt->scans, "Number of scans (frames)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", opt->seed, "Random seed of the synthetic rooms (or the LiDAR noise)");
  cmd->add_option("--beams", opt->beams, "Beams a scan (default 360)")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--fov", opt->fov_deg,
                  "Field of view in degrees, centred ahead (default 360; e.g. 270 with 1081 "
                  "beams is a 0.25 degree LiDAR)")
      ->check(CLI::Range(1.0, 360.0));
  cmd->add_option("--ranges", opt->ranges,
                  "rooms: walls and 0-12 obstacles (default); uniform: every range uniform "
                  "random up to the range (about 50 obstacles a scan at 360 beams)")
      ->check(CLI::IsMember({"rooms", "uniform"}));
  cmd->add_option("--room", opt->room,
                  "Simulate this room file or world with the LiDAR of --beams/--fov/--noise and "
                  "write the recording (as apfm simulate does) instead of synthetic scans");
  cmd->add_option("--noise", opt->noise_m, "LiDAR range noise sigma in metres (--room only)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->callback([opt] {
    if (!opt->room.empty()) {
      const std::size_t frames = writeSimulatedRun(*opt);
      std::cout << opt->out << ": " << frames << " frames of " << opt->beams << " beams\n";
      return;
    }
    if (opt->noise_m != 0.0) throw Error("--noise: only with --room (the rooms carry their own)");
    bench::SyntheticScanOptions scans;
    scans.beams = opt->beams;
    scans.fov_deg = opt->fov_deg;
    scans.uniform_ranges = opt->ranges == "uniform";
    if (!scans.uniform_ranges && scans.beams < 60) {
      throw Error("--beams: synthetic rooms need at least 60 beams (12 sectors of 5)");
    }
    const std::size_t bytes = bench::writePaperForcesFile(opt->out, opt->scans, opt->seed, scans);
    std::cout << opt->out << ": " << opt->scans << " scans of " << opt->beams << " beams, " << bytes
              << " bytes\n";
  });
}

}  // namespace apfm::cli
