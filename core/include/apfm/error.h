#pragma once

#include <stdexcept>
#include <string>

namespace apfm {

/// The one exception type of the project's readers and validators. `what()` is a complete
/// one-line message meant for a user: "<file>: <place>: <what is wrong>" where file and place
/// are known (place is "line L, column C" or a JSON path such as `forces[12].total[3]`).
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace apfm
