#pragma once

#include <memory>

#include "apfm/parameters.h"
#include "apfm/scan.h"
#include "apfm/solution.h"

namespace apfm {

/// A local planner: one scan in, the fields and the safe direction out. Stateless between
/// scans, so one planner may serve many threads. A new planner is one new subclass plus its
/// case in makePlanner.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual Solution solve(const Scan& scan) const = 0;
};

/// The planner that `params.method` (and for "apfm", `params.kernel`) names. Validates params
/// first; throws apfm::Error on bad ones.
std::unique_ptr<Planner> makePlanner(const Parameters& params);

}  // namespace apfm
