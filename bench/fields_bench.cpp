// Core fields: the spec's literal planner (baseline) against the fast one, on synthetic 360-beam
// scans of rooms with 0 to 12 obstacles, one scan per iteration, cycling through 130 scans.
#include <benchmark/benchmark.h>

#include <sstream>

#include "apfm/angles.h"
#include "apfm/bench/room_scans.h"
#include "apfm/method_registry.h"
#include "apfm/planner.h"

namespace apfm::bench {
namespace {

const std::vector<Scan>& scans() {
  static const std::vector<Scan> s = makeRoomScans(130, 7, Parameters{});
  return s;
}

void run(benchmark::State& state, const Planner& planner, bool into) {
  const std::vector<Scan>& all = scans();
  std::size_t k = 0;
  Solution out;
  for (auto _ : state) {
    if (into) {
      planner.solveInto(all[k], out);
    } else {
      out = planner.solve(all[k]);
    }
    benchmark::DoNotOptimize(out.safe_index);
    k = k + 1 == all.size() ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

// One pair per method of the registry that solves a scan into fields (the APFM with each
// kernel, the classic APF, whose reference is itself); "ours" reuses its Solution (solveInto),
// "ours_alloc" allocates a new one per scan as solve() does, to show what the buffers are worth.
void registerAll() {
  for (const Method& m : methods()) {
    if (!m.fields) continue;
    Parameters params;
    applyMethodWord(m.name, params);
    std::shared_ptr<const Planner> ref = makeReferencePlanner(params);
    std::shared_ptr<const Planner> fast = makePlanner(params);
    const std::string base = std::string("fields_") + m.name;
    benchmark::RegisterBenchmark((base + "/baseline").c_str(),
                                 [ref](benchmark::State& s) { run(s, *ref, false); });
    benchmark::RegisterBenchmark((base + "/ours").c_str(),
                                 [fast](benchmark::State& s) { run(s, *fast, true); });
    benchmark::RegisterBenchmark((base + "/ours_alloc").c_str(),
                                 [fast](benchmark::State& s) { run(s, *fast, false); });
  }
}

// Issue 29: a scan whose increment stays coarse modulo a turn with an obstacle every few beams,
// one obstacle per 4 of its 20,000 beams: the literal formula costs beams x obstacles. 200 and
// 360 degrees repeat their angles (every 9 beams, every beam): ours costs the period x obstacles
// plus the beams. 200.123 degrees and the golden angle (-137.5078) repeat none: ours splits the
// beams into a few strides that each advance by a fine step, so it costs what a fine scan does.
Scan coarseScan(double increment_deg) {
  Scan scan;
  scan.angle_min_rad = -kPi;
  scan.increment_rad = increment_deg * kPi / 180.0;
  scan.ranges_m.resize(20000);
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    scan.ranges_m[i] = i % 4 == 0 ? 0.3 + 0.001 * static_cast<double>(i % 97) : 5.0;
  }
  return scan;
}

void runOne(benchmark::State& state, const Planner& planner, const Scan& scan) {
  Solution out;
  for (auto _ : state) {
    planner.solveInto(scan, out);
    benchmark::DoNotOptimize(out.safe_index);
  }
  state.SetItemsProcessed(state.iterations());
}

void registerCoarse() {
  Parameters params;
  std::shared_ptr<const Planner> ref = makeReferencePlanner(params);
  std::shared_ptr<const Planner> fast = makePlanner(params);
  for (double increment : {200.0, 360.0, 200.123, -137.50776405003785}) {
    const Scan scan = coarseScan(increment);
    std::ostringstream name;
    name << "coarse_fields_" << increment << "deg_20000_beams";
    const std::string base = name.str();
    benchmark::RegisterBenchmark((base + "/baseline").c_str(), [ref, scan](benchmark::State& s) {
      runOne(s, *ref, scan);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((base + "/ours").c_str(), [fast, scan](benchmark::State& s) {
      runOne(s, *fast, scan);
    })->Unit(benchmark::kMillisecond);
  }
}

const bool registered = (registerAll(), registerCoarse(), true);

}  // namespace
}  // namespace apfm::bench
