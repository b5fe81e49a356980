// Loading a forces file in the paper's node format: the DOM baseline (nlohmann::json::parse of
// the whole file, then copying out) against readForcesFile. The file is made once per process,
// 30 scans (a tenth of the 53 MB file: `apfm bench load` times the full one).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "apfm/bench/dom_loader.h"
#include "apfm/bench/paper_file.h"
#include "apfm/forces_file.h"

namespace apfm::bench {
namespace {

class TemporaryForcesFile {
 public:
  TemporaryForcesFile()
      : path_((std::filesystem::temp_directory_path() /
               ("apfm_bench_load_" + std::to_string(::getpid()) + ".json"))
                  .string()),
        bytes_(writePaperForcesFile(path_, 30)) {}
  ~TemporaryForcesFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }
  std::size_t bytes() const { return bytes_; }

 private:
  std::string path_;
  std::size_t bytes_;
};

const TemporaryForcesFile& file() {
  static const TemporaryForcesFile f;
  return f;
}

template <typename Load>
void run(benchmark::State& state, Load load) {
  const TemporaryForcesFile& f = file();
  for (auto _ : state) {
    Run r = load(f.path());
    benchmark::DoNotOptimize(r.frames.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * f.bytes()));
}

void baseline(benchmark::State& state) { run(state, loadWithDom); }
void ours(benchmark::State& state) {
  run(state, [](const std::string& path) { return readForcesFile(path); });
}

BENCHMARK(baseline)->Name("load_paper_30_scans/baseline")->Unit(benchmark::kMillisecond);
BENCHMARK(ours)->Name("load_paper_30_scans/ours")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace apfm::bench
