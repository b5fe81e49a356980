#include "json_text_writer.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace apfm {

void JsonTextWriter::newline(std::size_t depth) {
  if (indent_ < 0) return;
  out_ += '\n';
  out_.append(depth * static_cast<std::size_t>(indent_), ' ');
}

void JsonTextWriter::beforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (empty_.empty()) return;  // the top-level value
  if (!empty_.back()) out_ += ',';
  empty_.back() = false;
  newline(empty_.size());
}

void JsonTextWriter::key(std::string_view name) {
  beforeValue();
  // Plain ASCII needs no escaping (all of our own keys); anything else is escaped as dump() does.
  const bool plain = std::all_of(name.begin(), name.end(), [](char c) {
    return c >= 0x20 && c < 0x7f && c != '"' && c != '\\';
  });
  if (plain) {
    out_ += '"';
    out_ += name;
    out_ += '"';
  } else {
    out_ += nlohmann::json(name).dump();
  }
  out_ += indent_ < 0 ? ":" : ": ";
  after_key_ = true;
}

void JsonTextWriter::open(char bracket) {
  beforeValue();
  out_ += bracket;
  empty_.push_back(true);
}

void JsonTextWriter::close(char bracket) {
  const bool was_empty = empty_.back();
  empty_.pop_back();
  if (!was_empty) newline(empty_.size());
  out_ += bracket;
}

void JsonTextWriter::number(double value) {
  beforeValue();
  if (!std::isfinite(value)) {
    out_ += "null";
    return;
  }
  // nlohmann's dump_float for IEEE doubles is exactly this call.
  char buffer[64];
  const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, value);
  out_.append(buffer, static_cast<std::size_t>(end - buffer));
}

void JsonTextWriter::integer(long long value) {
  beforeValue();
  out_ += std::to_string(value);
}

void JsonTextWriter::raw(std::string_view json_text) {
  beforeValue();
  out_ += json_text;
}

void JsonTextWriter::value(const nlohmann::json& value) {
  if (value.is_object() && !value.empty()) {
    beginObject();
    for (auto it = value.begin(); it != value.end(); ++it) {
      key(it.key());
      this->value(it.value());
    }
    endObject();
  } else if (value.is_array() && !value.empty()) {
    beginArray();
    for (const auto& element : value) this->value(element);
    endArray();
  } else if (value.is_number_float()) {
    number(value.get<double>());
  } else {
    beforeValue();
    out_ += value.dump();  // scalars, empty containers
  }
}

}  // namespace apfm
