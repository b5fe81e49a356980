#include "apfm/eval/run_metrics.h"

namespace apfm::eval {

bool RunMetrics::sameOutcome(const RunMetrics& o) const {
  return room == o.room && difficulty == o.difficulty && method == o.method && status == o.status &&
         steps == o.steps && path_length_m == o.path_length_m &&
         path_efficiency == o.path_efficiency && min_clearance_m == o.min_clearance_m &&
         mean_clearance_m == o.mean_clearance_m &&
         heading_oscillation_deg == o.heading_oscillation_deg && time_s == o.time_s &&
         score == o.score;
}

}  // namespace apfm::eval
