#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace apfm::python {

namespace py = pybind11;

/// A Python value as JSON: None, bool, int, float, str, lists and tuples, dicts with str keys,
/// and NumPy scalars and arrays (as their Python values). Throws apfm::Error naming `where` for
/// anything else (a set, an object).
nlohmann::json toJson(const py::handle& value, const std::string& where);
/// JSON as Python values (dicts, lists, str, int, float, bool, None).
py::object fromJson(const nlohmann::json& value);

}  // namespace apfm::python
