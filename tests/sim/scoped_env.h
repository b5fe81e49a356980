#pragma once

#include <cstdlib>
#include <map>
#include <optional>
#include <string>

namespace apfm::test {

/// For one test: the model and Fuel search variables and HOME unset (set() gives one a value),
/// and put back as they were after.
class Env {
 public:
  Env() {
    for (const char* name :
         {"GAZEBO_MODEL_PATH", "GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "SDF_PATH",
          "GZ_FUEL_CACHE_PATH", "HOME"}) {
      const char* v = std::getenv(name);
      saved_[name] = v ? std::optional<std::string>(v) : std::nullopt;
      unsetenv(name);
    }
  }
  ~Env() {
    for (const auto& [name, value] : saved_) {
      if (value) {
        setenv(name.c_str(), value->c_str(), 1);
      } else {
        unsetenv(name.c_str());
      }
    }
  }
  void set(const char* name, const std::string& value) { setenv(name, value.c_str(), 1); }

 private:
  std::map<std::string, std::optional<std::string>> saved_;
};

}  // namespace apfm::test
