#pragma once

#include "apfm/planner.h"

namespace apfm {

/// The classic artificial potential field of the paper's eq. (1)-(3) (Khatib), as the spec's
/// "The classic APF, for comparison" lays it out: forces are vectors, and each field array holds,
/// at every beam, the negated projection of the force onto that beam's direction.
class ApfPlanner final : public Planner {
 public:
  explicit ApfPlanner(const Parameters& params);
  Solution solve(const Scan& scan) const override;

 private:
  Parameters params_;
};

}  // namespace apfm
