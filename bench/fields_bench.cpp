// Core fields: the spec's literal planner (baseline) against the fast one, on synthetic 360-beam
// scans of rooms with 0 to 12 obstacles, one scan per iteration, cycling through 130 scans.
#include <benchmark/benchmark.h>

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

const bool registered = (registerAll(), true);

}  // namespace
}  // namespace apfm::bench
