#include "apfm/json_path.h"

#include <cmath>

#include "apfm/error.h"
#include "apfm/quoted.h"

namespace apfm {
namespace {

const char* typeName(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "something else";
}

}  // namespace

JsonPath JsonPath::key(const std::string& name) const {
  // A key is the file's text: escaped, so that it cannot cut or garble the message.
  const std::string shown = escapedExcerpt(name);
  return JsonPath(source_, path_.empty() ? shown : path_ + "." + shown);
}

JsonPath JsonPath::index(std::size_t i) const {
  return JsonPath(source_, path_ + "[" + std::to_string(i) + "]");
}

void JsonPath::fail(const std::string& message) const {
  throw Error(path_.empty() ? source_ + ": " + message : source_ + ": " + path_ + ": " + message);
}

double JsonPath::number(const nlohmann::json& value) const {
  if (!value.is_number()) fail(std::string("expected a number, found ") + typeName(value));
  const double d = value.get<double>();
  if (!std::isfinite(d)) fail("number out of range");
  return d;
}

double JsonPath::numberOrNull(const nlohmann::json& value) const {
  if (value.is_null()) return NAN;
  if (!value.is_number()) fail(std::string("expected a number or null, found ") + typeName(value));
  const double d = value.get<double>();
  if (!std::isfinite(d)) fail("number out of range");
  return d;
}

long long JsonPath::integer(const nlohmann::json& value, long long min, long long max) const {
  const double d = number(value);
  if (d != std::floor(d)) fail("expected a whole number");
  if (d < static_cast<double>(min) || d > static_cast<double>(max)) {
    fail("expected a whole number from " + std::to_string(min) + " to " + std::to_string(max));
  }
  return static_cast<long long>(d);
}

const std::string& JsonPath::string(const nlohmann::json& value) const {
  if (!value.is_string()) fail(std::string("expected a string, found ") + typeName(value));
  return value.get_ref<const std::string&>();
}

const nlohmann::json& JsonPath::object(const nlohmann::json& value) const {
  if (!value.is_object()) fail(std::string("expected an object, found ") + typeName(value));
  return value;
}

const nlohmann::json& JsonPath::array(const nlohmann::json& value) const {
  if (!value.is_array()) fail(std::string("expected an array, found ") + typeName(value));
  return value;
}

const nlohmann::json& JsonPath::required(const nlohmann::json& value,
                                         const std::string& name) const {
  object(value);
  const auto it = value.find(name);
  if (it == value.end()) fail("missing key " + quotedExcerpt(name));
  return *it;
}

void JsonPath::rejectUnknownKeys(const nlohmann::json& value,
                                 const std::vector<std::string>& allowed) const {
  object(value);
  for (const auto& [k, v] : value.items()) {
    bool known = false;
    for (const auto& a : allowed) known = known || a == k;
    if (!known) key(k).fail("unknown key " + quotedExcerpt(k));
  }
}

}  // namespace apfm
