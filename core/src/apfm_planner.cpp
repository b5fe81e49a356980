#include "apfm_planner.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "apfm/angles.h"
#include "apfm/obstacle_detector.h"
#include "hot_loop.h"
#include "obstacle_field.h"

namespace apfm {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

// Where g falls below 1e-40 (g decreases, spec invariant): found once per planner from shape()
// alone, so a new kernel gets the cut for free. Dropping terms below 1e-40 A changes no field
// by more than 1e-30 of its amplitude, far inside the spec's 1e-9.
double negligibleX(const Kernel& kernel) {
  constexpr double kNegligible = 1e-40;
  double hi = 1.0;
  while (kernel.shape(hi) >= kNegligible) {
    hi *= 2.0;
    if (hi > 1e12) return INFINITY;  // a heavy tail: never negligible within any scan
  }
  double lo = 0.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (kernel.shape(mid) >= kNegligible ? lo : hi) = mid;
  }
  return hi;
}

constexpr std::size_t kTotalChunk = 32;

// Beams split into `beams` interleaved sets (set r holds beams r, r + beams, r + 2 beams, ...)
// whose angles each advance by `step_rad` modulo a turn, with 0 < |step| <= pi/8: fine enough
// for the runs (addObstacleField). One set when the increment is fine, or fine modulo a turn.
struct Stride {
  std::size_t beams = 0;  ///< 0: no stride up to kMaxStride makes the step fine
  double step_rad = NAN;
};

// Dirichlet's approximation theorem: for every increment some p <= 16 has p x increment within
// 1/17 of a turn (21.2 degrees) of a whole number of turns, so the search always succeeds for
// a finite increment unless that p makes whole turns exactly (the step is then 0: anglePeriod's
// case) or the scan has fewer than p beams (the literal formula costs nothing there). Among
// the strides up to kMaxStride it takes the cheapest: each obstacle costs every beam once, plus
// a run or two per lobe of each set, n |step| / pi over the sets' turns and two per set. The
// golden angle (137.508 degrees) advances by 20.1 degrees every 8 beams but by 1.1 every 144:
// 8 sets of 2,500 beams lay about 2,200 runs an obstacle, 144 sets about 400.
constexpr std::size_t kMaxStride = 360;
Stride fineStride(double increment_rad, std::size_t beams) {
  auto fine = [](double step) { return std::abs(step) <= kPi / 8.0 && step != 0.0; };
  // A fine increment is used as it is, so that the runs lay beam i where angleRad(i) does.
  if (fine(increment_rad)) return {1, increment_rad};
  Stride best;
  double best_runs = INFINITY;
  for (std::size_t p = 1; p <= std::min(kMaxStride, beams); ++p) {
    const double sets = static_cast<double>(p);
    if (2.0 * sets >= best_runs) break;  // no larger stride can lay fewer runs
    // p x increment rounds; its rounding error (exact by fma) goes back into the wrapped step,
    // which a set of a million beams multiplies by a million.
    const double turns = sets * increment_rad;
    const double rounding = std::fma(sets, increment_rad, -turns);
    const double step = wrapAngle(turns) + rounding;
    if (!fine(step)) continue;
    const double runs = static_cast<double>(beams) * std::abs(step) / kPi + 2.0 * sets;
    if (runs < best_runs) {
      best = {p, step};
      best_runs = runs;
    }
  }
  return best;
}

// The smallest p <= kMaxPeriod for which p increments make whole turns to the precision of the
// angles themselves (p * |increment| within a few ulps of a multiple of 2 pi), so that beam i
// lies where beam i mod p does; 0 when none does. 200 degrees: 9 (five turns), 360: 1.
constexpr std::size_t kMaxPeriod = 360;
std::size_t anglePeriod(double increment_rad, std::size_t beams) {
  for (std::size_t p = 1; p <= std::min(kMaxPeriod, beams); ++p) {
    const double turns = static_cast<double>(p) * increment_rad;
    const double residue = std::abs(turns - kTwoPi * std::round(turns / kTwoPi));
    // The angles' own rounding (angle_min + i * increment) is about i * |increment| * eps: a
    // residue of a few ulps of p * |increment| moves beam i by less than that.
    if (residue <= 8.0 * std::numeric_limits<double>::epsilon() * std::abs(turns)) return p;
  }
  return 0;
}

// total = attractive + repulsive, and the smallest total of each chunk of kTotalChunk beams,
// from eight running minima side by side (one minimum would be a serial chain of comparisons).
// Only for totals without NaN: with one, the minimum would depend on the order of comparison.
APFM_HOT_LOOP void sumFields(const std::vector<double>& attractive,
                             const std::vector<double>& repulsive, std::vector<double>& total,
                             std::vector<double>& chunk_min) {
  static_assert(kTotalChunk % 8 == 0);
  const std::size_t n = attractive.size();
  const double* att = attractive.data();
  const double* rep = repulsive.data();
  double* tot = total.data();
  chunk_min.resize((n + kTotalChunk - 1) / kTotalChunk);
  const std::size_t whole = n / kTotalChunk;
  for (std::size_t k = 0; k < whole; ++k) {
    const std::size_t begin = k * kTotalChunk;
    const Double4 none = {INFINITY, INFINITY, INFINITY, INFINITY};
    Double4 m[2] = {none, none};
    for (std::size_t i = begin; i < begin + kTotalChunk; i += 8) {
      for (std::size_t h = 0; h < 2; ++h) {
        Double4 a, r;
        std::memcpy(&a, att + i + 4 * h, sizeof a);
        std::memcpy(&r, rep + i + 4 * h, sizeof r);
        const Double4 t = a + r;
        std::memcpy(tot + i + 4 * h, &t, sizeof t);
        // Lane by lane std::min(m, t): t where t < m, else m.
        const Mask4 take_t = t < m[h];
        m[h] = reinterpret_cast<Double4>((reinterpret_cast<Mask4>(t) & take_t) |
                                         (reinterpret_cast<Mask4>(m[h]) & ~take_t));
      }
    }
    double lowest = INFINITY;
    for (const Double4& v : m) {
      for (int l = 0; l < 4; ++l) lowest = std::min(lowest, v[l]);
    }
    chunk_min[k] = lowest;
  }
  if (whole < chunk_min.size()) {
    double m = INFINITY;
    for (std::size_t i = whole * kTotalChunk; i < n; ++i) {
      tot[i] = att[i] + rep[i];
      m = std::min(m, tot[i]);
    }
    chunk_min[whole] = m;
  }
}

}  // namespace

ApfmPlanner::ApfmPlanner(const Parameters& params, const Kernel& kernel)
    : params_(params),
      kernel_(kernel),
      goal_rad_(degToRad(params.goal_deg)),
      negligible_x_(negligibleX(kernel)) {}

Solution ApfmPlanner::solve(const Scan& scan) const {
  Solution s;
  solveInto(scan, s);
  return s;
}

void ApfmPlanner::solveInto(const Scan& scan, Solution& out) const {
  checkScanBounds(scan);
  const std::size_t n = scan.size();
  const bool attractive_finite = copyGeometry(scan, out);
  // `total` holds the cleaned ranges until the fields overwrite it: one buffer fewer.
  std::vector<double>& cleaned = out.total;
  cleanRanges(scan.ranges_m, params_.range_max, cleaned);
  // tan(width / 2) depends on the run's length alone for one increment: remembered per thread.
  thread_local double memo_increment = NAN;
  thread_local std::vector<double> tan_half_width;
  if (!(memo_increment == scan.increment_rad)) {
    memo_increment = scan.increment_rad;
    tan_half_width.assign(n + 1, NAN);
  }
  detectObstacles(scan, cleaned, params_, out.obstacles, &tan_half_width);
  setAmplitudes(out.obstacles, kernel_, params_.range_max);

  out.repulsive.assign(n, 0.0);
  const Stride stride = fineStride(scan.increment_rad, n);
  const std::size_t period =
      stride.beams != 1 && !out.obstacles.empty() ? anglePeriod(scan.increment_rad, n) : 0;
  if (period > 0) {
    addPeriodicFields(scan, out.obstacles, period, out.repulsive);
  } else if (stride.beams > 1 && !out.obstacles.empty()) {
    addStridedFields(scan, out.obstacles, stride.beams, stride.step_rad, out.repulsive);
  } else {
    for (const Obstacle& o : out.obstacles) {
      // No stride (stride.beams == 0, a NaN step) takes the literal formula beam by beam.
      addObstacleField(scan, o, 0, 1, stride.step_rad, out.repulsive);
    }
  }
  if (n == 0) {
    out.safe_index = 0;
    out.safe_angle_rad = goal_rad_;
    return;
  }
  // No total is NaN when the attractive field and the amplitudes are finite (the kernel is in
  // [0, 1]), and then the order of comparison does not matter; otherwise selectSafeBeam's own
  // ordered scan decides, as in the reference.
  bool finite = attractive_finite;
  for (const Obstacle& o : out.obstacles) finite = finite && std::isfinite(o.amplitude);
  if (finite) {
    thread_local std::vector<double> chunk_min;
    sumFields(out.attractive, out.repulsive, out.total, chunk_min);
    const double min_total = *std::min_element(chunk_min.begin(), chunk_min.end());
    out.safe_index =
        selectSafeBeam(out.total, out.angles_rad, goal_rad_, min_total, chunk_min, kTotalChunk);
  } else {
    for (std::size_t i = 0; i < n; ++i) out.total[i] = out.attractive[i] + out.repulsive[i];
    out.safe_index = selectSafeBeam(out.total, out.angles_rad, goal_rad_);
  }
  out.safe_angle_rad = wrapAngle(out.angles_rad[out.safe_index]);
}

bool ApfmPlanner::copyGeometry(const Scan& scan, Solution& out) const {
  const std::size_t n = scan.size();
  std::lock_guard lock(geometry_mutex_);
  Geometry& g = geometry_;
  if (g.beams != n || g.angle_min_rad != scan.angle_min_rad ||
      g.increment_rad != scan.increment_rad) {
    g.angle_min_rad = scan.angle_min_rad;
    g.increment_rad = scan.increment_rad;
    g.beams = n;
    g.angles_rad.resize(n);
    g.attractive.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double theta = scan.angleRad(i);
      g.angles_rad[i] = theta;
      g.attractive[i] = params_.gamma * std::abs(wrapAngle(goal_rad_ - theta));
    }
    g.attractive_finite = std::all_of(g.attractive.begin(), g.attractive.end(),
                                      [](double a) { return std::isfinite(a); });
  }
  out.angles_rad.assign(g.angles_rad.begin(), g.angles_rad.end());
  out.attractive.assign(g.attractive.begin(), g.attractive.end());
  return g.attractive_finite;
}

void ApfmPlanner::addPeriodicFields(const Scan& scan, const std::vector<Obstacle>& obstacles,
                                    std::size_t period, std::vector<double>& repulsive) const {
  // Summed over the obstacles in their order at each of the period's beams, as the literal
  // formula sums them at every beam.
  for (std::size_t r = 0; r < period; ++r) {
    double sum = 0.0;
    for (const Obstacle& o : obstacles) {
      if (o.amplitude != 0.0) sum += obstacleFieldAt(o, kernel_, scan.angleRad(r));
    }
    repulsive[r] = sum;
  }
  for (std::size_t i = period; i < repulsive.size(); ++i) repulsive[i] = repulsive[i - period];
}

void ApfmPlanner::addStridedFields(const Scan& scan, const std::vector<Obstacle>& obstacles,
                                   std::size_t stride, double step_rad,
                                   std::vector<double>& repulsive) const {
  const std::size_t n = repulsive.size();
  // Set r's beams side by side in `grouped`, from offset r * (n / stride) + min(r, n % stride):
  // the first n % stride sets have one beam more. Each obstacle's field goes to every set in
  // turn, so each beam sums the obstacles in their order, as the literal formula does.
  thread_local std::vector<double> grouped;
  grouped.assign(n, 0.0);
  const std::size_t shortest = n / stride, longer = n % stride;
  auto set = [&](std::size_t r) {
    return std::span<double>(grouped.data() + r * shortest + std::min(r, longer),
                             shortest + (r < longer ? 1 : 0));
  };
  for (const Obstacle& o : obstacles) {
    for (std::size_t r = 0; r < stride; ++r) addObstacleField(scan, o, r, stride, step_rad, set(r));
  }
  for (std::size_t r = 0; r < stride; ++r) {
    const std::span<const double> values = set(r);
    for (std::size_t j = 0; j < values.size(); ++j) repulsive[r + j * stride] = values[j];
  }
}

void ApfmPlanner::addObstacleField(const Scan& scan, const Obstacle& o, std::size_t first,
                                   std::size_t stride, double step_rad,
                                   std::span<double> out) const {
  if (o.amplitude == 0.0) return;
  const std::size_t n = out.size();
  const double step = std::abs(step_rad);
  const double dx = step / o.sigma_rad;
  if (!(step > 0.0) || !(o.sigma_rad > 0.0) || !std::isfinite(dx)) {
    // No fine stride (a non-finite or zero increment, or fewer beams than the stride would
    // need: a NaN step) or a degenerate sigma: the literal formula.
    for (std::size_t j = 0; j < n; ++j) {
      out[j] += obstacleFieldAt(o, kernel_, scan.angleRad(first + j * stride));
    }
    return;
  }
  // The set's beams lie at angleRad(first) + i * step_rad modulo a turn: with one set, a step
  // wrapped from an increment of 359.99 degrees lays them where -0.01 degrees does; with 9, an
  // increment of 200.123 degrees advances each set by 9 x 200.123 - 5 turns = 1.107 degrees.
  // Measured along the sweep, beam i lies b + i * step past the obstacle's centre. Its wrapped
  // distance |wrap(theta_k - theta_i)| is the distance from b + i * step to the nearest multiple
  // of 2 pi: lobe m owns (2 pi m - pi, 2 pi m + pi], and inside it the distance is
  // |i - q| * step, q the lobe centre's fractional beam index. So each lobe is two evenly spaced
  // runs, one approaching the centre and one leaving it.
  const double start = scan.angleRad(first);
  const double b = step_rad > 0.0 ? start - o.center_rad : o.center_rad - start;
  const double reach = negligible_x_ * o.sigma_rad;
  const bool whole_lobes = !(reach < kPi);
  auto boundary = [](double m) { return kTwoPi * m + kPi; };  // one expression: lobes tile exactly
  const double inv_step = 1.0 / step;
  auto firstBeamAbove = [&](double t) {  // the smallest i with b + i * step > t, within [0, n]
    const double i = std::floor((t - b) * inv_step) + 1.0;
    return static_cast<std::size_t>(std::clamp(i, 0.0, static_cast<double>(n)));
  };
  const double m_first = std::floor((b - kPi) * (1.0 / kTwoPi));
  const double m_last = std::ceil((b + static_cast<double>(n) * step + kPi) * (1.0 / kTwoPi));
  double* rep = out.data();
  // The runs go to the kernel in batches, so that it finds its powers of the step once per
  // obstacle instead of once per run; a scan of one turn has three or four.
  constexpr std::size_t kBatch = 8;
  ShapeRun runs[kBatch];
  std::size_t count = 0;
  auto add = [&](const ShapeRun& run) {
    runs[count++] = run;
    if (count == kBatch) {
      kernel_.addShapeRuns(o.amplitude, dx, std::span<const ShapeRun>(runs, count));
      count = 0;
    }
  };
  for (double m = m_first; m <= m_last; m += 1.0) {
    const double centre = kTwoPi * m;
    const std::size_t lo = firstBeamAbove(whole_lobes ? boundary(m - 1.0) : centre - reach);
    const std::size_t end = firstBeamAbove(whole_lobes ? boundary(m) : centre + reach);
    if (lo >= end) continue;
    const double q = (centre - b) * inv_step;
    const std::size_t split = static_cast<std::size_t>(
        std::clamp(std::ceil(q), static_cast<double>(lo), static_cast<double>(end)));
    if (split > lo) {
      add({(q - static_cast<double>(lo)) * dx, true, std::span<double>(rep + lo, split - lo)});
    }
    if (end > split) {
      add({(static_cast<double>(split) - q) * dx, false,
           std::span<double>(rep + split, end - split)});
    }
  }
  if (count > 0) kernel_.addShapeRuns(o.amplitude, dx, std::span<const ShapeRun>(runs, count));
}

}  // namespace apfm
