#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <span>
#include <type_traits>

#include "apfm/kernel.h"
#include "hot_loop.h"

namespace apfm {

/// p[j] = ratio^j for j < len, by doubling: each entry is at most log2(len) products of powers
/// got by squaring, so its relative error stays within about len ulp (a running product of
/// one multiplication per entry would give the same bound but a serial chain the CPU cannot
/// overlap).
inline void fillPowers(double ratio, double* p, std::size_t len) {
  if (len == 0) return;
  p[0] = 1.0;
  double step = ratio;
  for (std::size_t have = 1; have < len; have *= 2) {
    const std::size_t end = std::min(2 * have, len);
    for (std::size_t j = have; j < end; ++j) p[j] = p[j - have] * step;
    step *= step;
  }
}

/// f(p) = p, the Laplace kernel's: addExpRun then folds the amplitude into p, one product less.
struct LinearInP {
  double operator()(double p) const { return p; }
};

/// What every run of one step in x shares: the ratio's powers in both directions.
struct ExpRunSteps {
  static constexpr std::size_t kLanes = 8;
  double leaving_power[kLanes];      ///< exp(-rate * step_x)^l, x growing along the run
  double approaching_power[kLanes];  ///< its inverse's powers, x shrinking along the run
  double leaving_step = 0.0, approaching_step = 0.0;  ///< the eighth powers
};

inline void fillSteps(double rate, double step_x, ExpRunSteps& steps) {
  constexpr std::size_t kHalf = ExpRunSteps::kLanes / 2;
  const double leaving = std::exp(-rate * step_x);
  fillPowers(leaving, steps.leaving_power, ExpRunSteps::kLanes);
  fillPowers(1.0 / leaving, steps.approaching_power, ExpRunSteps::kLanes);
  steps.leaving_step = steps.leaving_power[kHalf] * steps.leaving_power[kHalf];
  steps.approaching_step = steps.approaching_power[kHalf] * steps.approaching_power[kHalf];
}

/// True when the lanes of a run can step by ratio^8 without the exps of a block over- or
/// underflowing. The Laplace lanes step by ratio^16, which may over- or underflow where ratio^8
/// does not; but then a run within the 700 bound is shorter than 17 beams, so the value that
/// stepped is never used.
inline bool lanesFit(double rate, double x0, double dx, std::size_t n) {
  const double x_last = x0 + static_cast<double>(n) * dx;
  return n >= 4 && rate * std::abs(dx) * ExpRunSteps::kLanes <= 600.0 &&
         rate * std::max(x0, x_last) <= 700.0;
}

/// One run by lanes (lanesFit holds). Eight interleaved lanes each step by ratio^8, so the CPU
/// overlaps (and vectorizes) eight multiplications instead of waiting on one chain, and every
/// kBlock beams the lanes re-anchor on an exact exp, so rounding never builds up past 32 steps
/// (about 1e-14 relative).
template <typename ShapeOfP>
[[gnu::always_inline]] inline void addLanes(double amplitude, double rate, double x0, double dx,
                                            std::span<double> out, const ExpRunSteps& steps,
                                            ShapeOfP shapeOfP) {
  constexpr std::size_t kLanes = ExpRunSteps::kLanes;
  constexpr std::size_t kBlock = 256;
  const std::size_t n = out.size();
  const double* lane_power = dx >= 0.0 ? steps.leaving_power : steps.approaching_power;
  const double step = dx >= 0.0 ? steps.leaving_step : steps.approaching_step;
  double* o = out.data();
  for (std::size_t start = 0; start < n; start += kBlock) {
    const double base = std::exp(-rate * (x0 + static_cast<double>(start) * dx));
    const std::size_t stop = std::min(n, start + kBlock);
    std::size_t j = start;
    double p[kLanes];
    if constexpr (std::is_same_v<ShapeOfP, LinearInP>) {
      // Two sets of eight lanes, each a step of ratio^16 ahead: twice the chains in flight.
      const double scaled = amplitude * base;
      Double4 a0, a1, b0, b1;
      for (std::size_t l = 0; l < 4; ++l) {
        a0[l] = scaled * lane_power[l];
        a1[l] = scaled * lane_power[4 + l];
      }
      const Double4 s8 = {step, step, step, step};
      b0 = a0 * s8;
      b1 = a1 * s8;
      const Double4 s16 = s8 * s8;
      for (; j + 2 * kLanes <= stop; j += 2 * kLanes) {
        Double4 v0, v1, v2, v3;
        std::memcpy(&v0, o + j, sizeof v0);
        std::memcpy(&v1, o + j + 4, sizeof v1);
        std::memcpy(&v2, o + j + 8, sizeof v2);
        std::memcpy(&v3, o + j + 12, sizeof v3);
        v0 += a0;
        v1 += a1;
        v2 += b0;
        v3 += b1;
        std::memcpy(o + j, &v0, sizeof v0);
        std::memcpy(o + j + 4, &v1, sizeof v1);
        std::memcpy(o + j + 8, &v2, sizeof v2);
        std::memcpy(o + j + 12, &v3, sizeof v3);
        a0 *= s16;
        a1 *= s16;
        b0 *= s16;
        b1 *= s16;
      }
      if (j + kLanes <= stop) {
        Double4 v0, v1;
        std::memcpy(&v0, o + j, sizeof v0);
        std::memcpy(&v1, o + j + 4, sizeof v1);
        v0 += a0;
        v1 += a1;
        std::memcpy(o + j, &v0, sizeof v0);
        std::memcpy(o + j + 4, &v1, sizeof v1);
        a0 = b0;
        a1 = b1;
        j += kLanes;
      }
      std::memcpy(p, &a0, sizeof a0);
      std::memcpy(p + 4, &a1, sizeof a1);
      for (std::size_t l = 0; j < stop; ++j, ++l) o[j] += p[l];
    } else {
      for (std::size_t l = 0; l < kLanes; ++l) p[l] = base * lane_power[l];
      for (; j + kLanes <= stop; j += kLanes) {
        for (std::size_t l = 0; l < kLanes; ++l) {
          o[j + l] += amplitude * shapeOfP(p[l]);
          p[l] *= step;
        }
      }
      for (std::size_t l = 0; j < stop; ++j, ++l) o[j] += amplitude * shapeOfP(p[l]);
    }
  }
}

/// One exp a beam: short runs, and exps that would over- or underflow inside a block.
template <typename ShapeOfP>
[[gnu::always_inline]] inline void addExact(double amplitude, double rate, double x0, double dx,
                                            std::span<double> out, ShapeOfP shapeOfP) {
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] += amplitude * shapeOfP(std::exp(-rate * (x0 + static_cast<double>(j) * dx)));
  }
}

/// The fast path of kernels whose g is a function f of p = exp(-rate * x) (laplace: f(p) = p;
/// sech and logistic: rational in p), over every run of one obstacle (Kernel::addShapeRuns):
/// over evenly spaced x, p is a geometric sequence. Adds amplitude * f(p_j) to each run's
/// out[j], p_j = exp(-rate * (x0 + j * dx)), dx = -step_x on approaching runs, else step_x. The
/// powers of the step are found once for all the runs.
template <typename ShapeOfP>
APFM_HOT_LOOP void addExpRuns(double amplitude, double rate, double step_x,
                              std::span<const ShapeRun> runs, ShapeOfP shapeOfP) {
  ExpRunSteps steps;
  bool have_steps = false;
  for (const ShapeRun& run : runs) {
    const double dx = run.approaching ? -step_x : step_x;
    if (!lanesFit(rate, run.x0, dx, run.out.size())) {
      addExact(amplitude, rate, run.x0, dx, run.out, shapeOfP);
      continue;
    }
    if (!have_steps) {
      fillSteps(rate, step_x, steps);
      have_steps = true;
    }
    addLanes(amplitude, rate, run.x0, dx, run.out, steps, shapeOfP);
  }
}

/// One run of addExpRuns (Kernel::addShapeRun): x_j = x0 + j * dx, dx of either sign.
template <typename ShapeOfP>
inline void addExpRun(double amplitude, double rate, double x0, double dx, std::span<double> out,
                      ShapeOfP shapeOfP) {
  const ShapeRun run{x0, dx < 0.0, out};
  addExpRuns(amplitude, rate, std::abs(dx), std::span<const ShapeRun>(&run, 1), shapeOfP);
}

}  // namespace apfm
