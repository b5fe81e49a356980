#include <algorithm>

#include "apfm/error.h"
#include "apfm/kernel.h"
#include "kernels.h"

namespace apfm {
namespace {

// The one list of kernels. A static library drops object files nobody references, so kernels
// cannot register themselves from their own files: a new kernel adds its line here.
const std::vector<const Kernel*>& registry() {
  static const std::vector<const Kernel*> kernels = {&laplaceKernel(), &gaussianKernel(),
                                                     &sechKernel(), &logisticKernel()};
  return kernels;
}

}  // namespace

const Kernel& kernelByName(std::string_view name) {
  for (const Kernel* k : registry()) {
    if (k->name() == name) return *k;
  }
  std::string known;
  for (const auto& n : kernelNames()) known += (known.empty() ? "" : ", ") + n;
  throw Error("unknown kernel '" + std::string(name) + "'; known kernels: " + known);
}

std::vector<std::string> kernelNames() {
  std::vector<std::string> names;
  for (const Kernel* k : registry()) names.emplace_back(k->name());
  return names;
}

}  // namespace apfm
