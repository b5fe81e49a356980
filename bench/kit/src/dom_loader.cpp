#include "apfm/bench/dom_loader.h"

#include <nlohmann/json.hpp>

#include "apfm/forces_file.h"
#include "apfm/json_file.h"

namespace apfm::bench {

Run loadWithDom(const std::string& path) {
  const nlohmann::json doc = nlohmann::json::parse(readTextFile(path));
  return runFromJson(doc, path);
}

}  // namespace apfm::bench
