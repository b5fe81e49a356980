#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>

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

/// exp(-a) for a >= 0, remembered per thread: the runs of one obstacle share their ratio, and
/// the planner lays down an obstacle's runs one after another.
inline double ratioExp(double a) {
  thread_local double last_a = -1.0, last_value = 0.0;
  if (a != last_a) {
    last_a = a;
    last_value = std::exp(-a);
  }
  return last_value;
}

/// The fast path of kernels whose g is a function f of p = exp(-rate * x) (laplace: f(p) = p;
/// sech and logistic: rational in p). Over evenly spaced x, p is a geometric sequence. Eight
/// interleaved lanes each step by ratio^8, so the CPU overlaps (and vectorizes) eight
/// multiplications instead of waiting on one chain, and every kBlock beams the lanes re-anchor
/// on an exact exp, so rounding never builds up past 32 steps (about 1e-14 relative). Adds
/// amplitude * f(p_j) to out[j] with p_j = exp(-rate * (x0 + j * dx)).
template <typename ShapeOfP>
APFM_HOT_LOOP void addExpRun(double amplitude, double rate, double x0, double dx,
                             std::span<double> out, ShapeOfP shapeOfP) {
  constexpr std::size_t kLanes = 8;
  constexpr std::size_t kBlock = 256;
  const std::size_t n = out.size();
  const double x_last = x0 + static_cast<double>(n) * dx;
  if (n < 4 || rate * std::abs(dx) * kLanes > 600.0 || rate * std::max(x0, x_last) > 700.0) {
    // Short runs, or exps that would over- or underflow inside a block: one exp a beam.
    for (std::size_t j = 0; j < n; ++j) {
      out[j] += amplitude * shapeOfP(std::exp(-rate * (x0 + static_cast<double>(j) * dx)));
    }
    return;
  }
  // An approaching run grows by the inverse of the leaving run's ratio.
  const double leaving = ratioExp(rate * std::abs(dx));
  double lane_power[kLanes];  // ratio^l
  fillPowers(dx >= 0.0 ? leaving : 1.0 / leaving, lane_power, kLanes);
  const double step = lane_power[kLanes / 2] * lane_power[kLanes / 2];  // ratio^8
  double* o = out.data();
  for (std::size_t start = 0; start < n; start += kBlock) {
    const double base = std::exp(-rate * (x0 + static_cast<double>(start) * dx));
    const std::size_t stop = std::min(n, start + kBlock);
    std::size_t j = start;
    double p[kLanes];
    if constexpr (std::is_same_v<ShapeOfP, LinearInP>) {
      for (std::size_t l = 0; l < kLanes; ++l) p[l] = amplitude * base * lane_power[l];
      for (; j + kLanes <= stop; j += kLanes) {
        for (std::size_t l = 0; l < kLanes; ++l) {
          o[j + l] += p[l];
          p[l] *= step;
        }
      }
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

}  // namespace apfm
