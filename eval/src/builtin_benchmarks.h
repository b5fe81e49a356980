#pragma once

#include <string>
#include <utility>
#include <vector>

namespace apfm::eval {

/// The protocol files of samples/benchmarks, compiled in (name, JSON text): the built-in names
/// of `evaluate --benchmark` work wherever the program is, with no data folder beside it.
const std::vector<std::pair<std::string, std::string>>& builtinBenchmarkFiles();

}  // namespace apfm::eval
