#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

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

/// The fast path of kernels whose g is a function f of p = exp(-rate * x) (laplace: f(p) = p;
/// sech and logistic: rational in p). Over evenly spaced x, p is a geometric sequence: each block
/// of beams takes one exact exp for its first beam and a shared table of ratio powers for the
/// rest, so rounding never accumulates past one block. Adds amplitude * f(p_j) to out[j] with
/// p_j = exp(-rate * (x0 + j * dx)).
template <typename ShapeOfP>
void addExpRun(double amplitude, double rate, double x0, double dx, std::span<double> out,
               ShapeOfP shapeOfP) {
  constexpr std::size_t kBlock = 64;
  const std::size_t n = out.size();
  if (n == 0) return;
  const std::size_t len = std::min(n, kBlock);
  if (rate * std::abs(dx) * static_cast<double>(len - 1) > 600.0) {
    // Beams so far apart in x that the ratio table would over- or underflow.
    for (std::size_t j = 0; j < n; ++j) {
      out[j] += amplitude * shapeOfP(std::exp(-rate * (x0 + static_cast<double>(j) * dx)));
    }
    return;
  }
  double powers[kBlock];
  fillPowers(std::exp(-rate * dx), powers, len);
  for (std::size_t start = 0; start < n; start += kBlock) {
    const double base = std::exp(-rate * (x0 + static_cast<double>(start) * dx));
    double* o = out.data() + start;
    // A fixed trip count for whole blocks lets the compiler vectorize the loop.
    if (n - start >= kBlock) {
      for (std::size_t j = 0; j < kBlock; ++j) o[j] += amplitude * shapeOfP(base * powers[j]);
    } else {
      for (std::size_t j = 0; j < n - start; ++j) o[j] += amplitude * shapeOfP(base * powers[j]);
    }
  }
}

}  // namespace apfm
