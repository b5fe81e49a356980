#pragma once

#include <string>

#include "apfm/run.h"

namespace apfm::bench {

/// The loading baseline: what the paper's Plotter does, the whole file parsed by
/// nlohmann::json::parse into a DOM, then copied out into frames (apfm::runFromJson).
Run loadWithDom(const std::string& path);

}  // namespace apfm::bench
