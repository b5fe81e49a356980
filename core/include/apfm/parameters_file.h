#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "apfm/json_path.h"
#include "apfm/parameters.h"

namespace apfm {

/// Parameters files (formats.md): missing names keep the values of `base`, an unknown name is an
/// error naming it. The result is validated. Throws apfm::Error.
Parameters readParametersFile(const std::string& path, const Parameters& base = Parameters{});
Parameters parametersFromJson(const nlohmann::json& value, const JsonPath& where,
                              const Parameters& base = Parameters{});
/// Every parameter, as a parameters file would hold it.
nlohmann::json parametersToJson(const Parameters& params);

}  // namespace apfm
