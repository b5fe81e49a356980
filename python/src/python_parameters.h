#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "apfm/parameters.h"

namespace apfm::python {

namespace py = pybind11;

/// A path given as str or os.PathLike, as a str.
std::string pathOf(const py::handle& path, const std::string& what);

/// `params` as a parameters file's JSON: null for None, the dict as given, or the file read (a
/// str or os.PathLike path). Throws apfm::Error.
nlohmann::json parametersJson(const py::object& params);
/// The name errors give `params`: its path, or "params".
std::string parametersSource(const py::object& params);

/// The parameters of a call, in the command line's order (method_options.h): `base`, then
/// `params` (as parametersJson reads it), then the sensor's own range, then `overrides` (keyword
/// arguments named as a parameters file's keys). An override `method` is one word of the method
/// registry (laplace, ..., dwa, exec:COMMAND), or "apfm" for the APFM with `kernel`'s kernel.
/// Validated unless `validate` is false (for a caller whose planner validates them, as
/// makePlanner does, with the same message). Throws apfm::Error naming the place ("keyword
/// arguments: bogus: ...") or, for a bad value of a flag's key, validate()'s message.
Parameters callParameters(const py::object& params, const py::dict& overrides,
                          std::optional<double> sensor_range_max_m = std::nullopt,
                          const Parameters& base = Parameters{}, bool validate = true);

}  // namespace apfm::python
