#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace apfm {

/// One run of beams for Kernel::addShapeRuns: out[j] lies at x = x0 + j * dx, dx the call's step
/// in x, negated when the run approaches the obstacle's centre.
/// An aggregate without default values, so that the planner's batch of runs costs no zeroing.
struct ShapeRun {
  double x0;
  bool approaching;
  std::span<double> out;
};

/// A potential function's shape g(x) of x = |wrap(theta_k - theta_i)| / sigma_k (spec 4, "Every
/// kernel, one rule"). Invariants: g(0) = 1, g decreasing, g(x) > 0 for finite x. The amplitude
/// follows as A_k = (range_max - d_k) / g(1). A new potential function is a new Kernel subclass
/// in its own file plus its line in kernel_registry.cpp.
class Kernel {
 public:
  virtual ~Kernel() = default;
  /// The name used in parameter files and command lines ("laplace", "gaussian", ...).
  virtual std::string_view name() const = 0;
  /// g(x) for x >= 0.
  virtual double shape(double x) const = 0;
  /// g(1): the value at the enlarged obstacle's edge.
  double edgeValue() const { return shape(1.0); }

  /// Adds `amplitude * g(x0 + j * dx)` to `out[j]` for every j: one obstacle's field along a run
  /// of evenly spaced beams, the planner's inner loop. `dx` may be negative (the run approaches
  /// the obstacle's centre); every x0 + j * dx is >= 0 up to rounding, and x stays within the
  /// range where g is not negligible (the planner cuts runs there). The default calls shape()
  /// for each beam, so a new kernel needs nothing more; a kernel whose g has a recurrence over
  /// evenly spaced x overrides it to skip the per-beam transcendental, staying within 1e-12
  /// relative of shape().
  virtual void addShapeRun(double amplitude, double x0, double dx, std::span<double> out) const;
  /// addShapeRun over each of one obstacle's runs, all with the step `step_x` > 0 in x: the
  /// default calls addShapeRun per run; a kernel with setup per step (a ratio and its powers)
  /// shares it between the runs.
  virtual void addShapeRuns(double amplitude, double step_x, std::span<const ShapeRun> runs) const;
};

/// The kernel of that name; throws apfm::Error naming the known kernels when there is none.
const Kernel& kernelByName(std::string_view name);
/// Names of every registered kernel, in registration order ("laplace" first).
std::vector<std::string> kernelNames();

}  // namespace apfm
