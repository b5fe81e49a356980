#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace apfm {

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
};

/// The kernel of that name; throws apfm::Error naming the known kernels when there is none.
const Kernel& kernelByName(std::string_view name);
/// Names of every registered kernel, in registration order ("laplace" first).
std::vector<std::string> kernelNames();

}  // namespace apfm
