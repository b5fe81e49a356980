#include "python_parameters.h"

#include <algorithm>

#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/method_registry.h"
#include "apfm/parameters_file.h"
#include "python_json.h"

namespace apfm::python {

std::string pathOf(const py::handle& path, const std::string& what) {
  if (py::isinstance<py::str>(path) || py::hasattr(path, "__fspath__")) {
    return py::module_::import("os").attr("fspath")(path).cast<std::string>();
  }
  throw Error(what + ": want a path (str or os.PathLike), not " +
              py::repr(path).cast<std::string>());
}

nlohmann::json parametersJson(const py::object& params) {
  if (params.is_none()) return nullptr;
  if (py::isinstance<py::dict>(params)) return toJson(params, "params");
  return readJsonFile(pathOf(params, "params"));
}

std::string parametersSource(const py::object& params) {
  return params.is_none() || py::isinstance<py::dict>(params) ? std::string("params")
                                                              : pathOf(params, "params");
}

namespace {

double number(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::bool_>(value) ||
      !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
        py::hasattr(value, "__float__"))) {
    throw Error(name + ": want a number, not " + py::repr(value).cast<std::string>());
  }
  return value.cast<double>();
}

std::string text(const py::handle& value, const std::string& name) {
  if (!py::isinstance<py::str>(value)) {
    throw Error(name + ": want a str, not " + py::repr(value).cast<std::string>());
  }
  return value.cast<std::string>();
}

}  // namespace

Parameters callParameters(const py::object& params, const py::dict& overrides,
                          std::optional<double> sensor_range_max_m, const Parameters& base,
                          bool validate) {
  Parameters p = base;
  if (const nlohmann::json file = parametersJson(params); !file.is_null()) {
    p = parametersFromJson(file, JsonPath(parametersSource(params)), base);
  }
  if (sensor_range_max_m) p.range_max = *sensor_range_max_m;
  // Keys other than the command line's flags go through the parameters file's reader first;
  // the flags' keys are then set as the options set them, so that a bad value gets the message
  // `--threshold` gets.
  static const std::vector<std::string> kFlags = {"threshold", "gamma",  "goal_deg", "robot_width",
                                                  "range_max", "kernel", "method"};
  nlohmann::json rest = nlohmann::json::object();
  for (const auto& [key, value] : overrides) {
    const std::string name = key.cast<std::string>();
    if (std::find(kFlags.begin(), kFlags.end(), name) == kFlags.end()) {
      rest[name] = toJson(value, name);
    }
  }
  if (!rest.empty()) p = parametersFromJson(rest, JsonPath("keyword arguments"), p);
  for (const auto& [key, value] : overrides) {
    const std::string name = key.cast<std::string>();
    if (name == "threshold") {
      p.threshold = number(value, name);
    } else if (name == "gamma") {
      p.gamma = number(value, name);
    } else if (name == "goal_deg") {
      p.goal_deg = number(value, name);
    } else if (name == "robot_width") {
      p.robot_width = number(value, name);
    } else if (name == "range_max") {
      p.range_max = number(value, name);
    } else if (name == "kernel") {
      p.kernel = text(value, name);
    }
  }
  if (overrides.contains("method")) {
    // One word of the method registry, as --method takes it ("apfm": APFM with the kernel
    // keyword's kernel); a kernel keyword then beats a kernel word, as --kernel does.
    const std::string method = text(overrides["method"], "method");
    if (method == "apfm") {
      p.method = "apfm";
    } else {
      applyMethodWord(method, p);
    }
    if (overrides.contains("kernel")) p.kernel = text(overrides["kernel"], "kernel");
  }
  if (validate) p.validate();
  return p;
}

}  // namespace apfm::python
