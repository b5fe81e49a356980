#include "python_json.h"

#include <pybind11_json/pybind11_json.hpp>

#include "apfm/error.h"

namespace apfm::python {

nlohmann::json toJson(const py::handle& value, const std::string& where) {
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(key)) {
        throw Error(where + ": a key is " + py::repr(key).cast<std::string>() + ", not a str");
      }
      const std::string name = key.cast<std::string>();
      out[name] = toJson(item, where + "." + name);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& item : value) {
      out.push_back(toJson(item, where + "[" + std::to_string(i++) + "]"));
    }
    return out;
  }
  // NumPy scalars and arrays (np.float32(0.5), np.arange(3)) as the Python values they hold.
  if (py::hasattr(value, "dtype") && py::hasattr(value, "tolist")) {
    return toJson(value.attr("tolist")(), where);
  }
  if (value.is_none() || py::isinstance<py::bool_>(value) || py::isinstance<py::int_>(value) ||
      py::isinstance<py::float_>(value) || py::isinstance<py::str>(value)) {
    return pyjson::to_json(value);
  }
  throw Error(where + ": " + py::repr(value).cast<std::string>() +
              " is not a JSON value (None, bool, int, float, str, list, dict)");
}

py::object fromJson(const nlohmann::json& value) { return pyjson::from_json(value); }

}  // namespace apfm::python
