#pragma once

#include "apfm/kernel.h"

namespace apfm {

// One accessor per kernel file; each returns a process-wide immutable instance.
const Kernel& laplaceKernel();
const Kernel& gaussianKernel();
const Kernel& sechKernel();
const Kernel& logisticKernel();

}  // namespace apfm
