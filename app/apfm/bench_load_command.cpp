#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

#include "apfm/bench/dom_loader.h"
#include "apfm/bench/stopwatch.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "command.h"

namespace apfm::cli {
namespace {

// Enough of a Run to tell two loads apart: frames, samples, and a sum of every number.
struct Digest {
  std::size_t frames = 0, samples = 0;
  double sum = 0.0;
  bool operator==(const Digest&) const = default;
};

Digest digest(const Run& run) {
  Digest d;
  d.frames = run.frames.size();
  for (const Frame& f : run.frames) {
    for (const FieldSeries* s : {&f.repulsive, &f.attractive, &f.total}) {
      d.samples += s->size();
      for (const FieldSample& x : *s) d.sum += x.angle_deg + x.magnitude;
    }
    if (f.scan) {
      for (double r : f.scan->ranges_m) d.sum += r;
    }
  }
  return d;
}

template <typename Load>
double medianSeconds(int repeat, Load load, Digest& out) {
  std::vector<double> times;
  for (int i = 0; i < repeat; ++i) {
    bench::Stopwatch watch;
    const Run run = load();
    times.push_back(watch.seconds());
    out = digest(run);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

void addBenchLoadCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "load",
      "Load a forces file the paper's Plotter's way (nlohmann::json::parse into a DOM, then copy "
      "out) and ours (readForcesFile, as apfm inspect and the plotter); print both times and the "
      "ratio");
  struct Options {
    std::string file;
    int repeat = 3;
    std::string only;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("file", opt->file, "Forces file (apfm bench make-file writes one)")->required();
  cmd->add_option("--repeat", opt->repeat, "Loads per side; the median is shown")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--only", opt->only,
                  "Run one side only (baseline or ours), once, and print its peak memory: for "
                  "/usr/bin/time -v")
      ->check(CLI::IsMember({"baseline", "ours"}));
  cmd->callback([opt] {
    const std::string& path = opt->file;
    auto baseline = [&] { return bench::loadWithDom(path); };
    auto ours = [&] { return readForcesFile(path); };
    std::error_code ec;
    const double mb = static_cast<double>(std::filesystem::file_size(path, ec)) / 1e6;
    if (ec) throw Error(path + ": no such file");
    Digest a, b;
    if (!opt->only.empty()) {
      const double t =
          opt->only == "ours" ? medianSeconds(1, ours, b) : medianSeconds(1, baseline, a);
      std::printf("%s: %.3f s, peak RSS %.1f MB (file %.1f MB, %.2fx)\n", opt->only.c_str(), t,
                  peakRssMb(), mb, peakRssMb() / mb);
      return;
    }
    const double t_base = medianSeconds(opt->repeat, baseline, a);
    const double t_ours = medianSeconds(opt->repeat, ours, b);
    std::printf("file %s: %.1f MB, %zu frames, %zu field samples\n", path.c_str(), mb, a.frames,
                a.samples);
    std::printf("baseline (nlohmann DOM, then copy out): %.3f s (median of %d)\n", t_base,
                opt->repeat);
    std::printf("ours (readForcesFile): %.3f s (median of %d)\n", t_ours, opt->repeat);
    std::printf("same result: %s\n", a == b ? "yes" : "NO");
    std::printf("ratio %.3f (ours / baseline; %.1fx faster)\n", t_ours / t_base, t_base / t_ours);
    if (!(a == b)) throw Error(path + ": the two loaders disagree");
  });
}

}  // namespace apfm::cli
