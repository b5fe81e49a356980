#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace apfm {

/// A position inside a JSON document, for error messages: `forces[12].total[3].magnitude`.
/// Readers pass one down while they walk a DOM; the accessors throw apfm::Error
/// "<source>: <path>: <what>" when the value is missing or of the wrong type.
class JsonPath {
 public:
  explicit JsonPath(std::string source, std::string path = "")
      : source_(std::move(source)), path_(std::move(path)) {}

  JsonPath key(const std::string& name) const;
  JsonPath index(std::size_t i) const;
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }

  /// Throws apfm::Error "<source>: <path>: <message>" (or "<source>: <message>" at the root).
  [[noreturn]] void fail(const std::string& message) const;

  /// A finite number (JSON integer or float).
  double number(const nlohmann::json& value) const;
  /// A number, or NaN for JSON null.
  double numberOrNull(const nlohmann::json& value) const;
  /// A whole number in [min, max].
  long long integer(const nlohmann::json& value, long long min, long long max) const;
  const std::string& string(const nlohmann::json& value) const;
  const nlohmann::json& object(const nlohmann::json& value) const;
  const nlohmann::json& array(const nlohmann::json& value) const;
  /// The member `name` of an object `value` (this path is the object's); fails when missing.
  const nlohmann::json& required(const nlohmann::json& value, const std::string& name) const;
  /// Fails naming the first key of `value` not in `allowed`.
  void rejectUnknownKeys(const nlohmann::json& value,
                         const std::vector<std::string>& allowed) const;

 private:
  std::string source_;
  std::string path_;
};

}  // namespace apfm
