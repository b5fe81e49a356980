#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace apfm {

/// Writes JSON text straight into a string, byte for byte as nlohmann::json::dump(indent) lays
/// out the same document (indent < 0: compact), without building the document: the writer of
/// the big arrays of forces files and journals. The caller gives an object's keys in the order
/// nlohmann keeps them (sorted). Numbers are formatted by nlohmann's own shortest round-trip
/// formatter, so they are the very same characters.
class JsonTextWriter {
 public:
  JsonTextWriter(std::string& out, int indent) : out_(out), indent_(indent) {}

  void beginObject() { open('{'); }
  void endObject() { close('}'); }
  void beginArray() { open('['); }
  void endArray() { close(']'); }
  /// The next member's key (inside an object); its value follows.
  void key(std::string_view name);
  void number(double value);
  void integer(long long value);
  /// Any small document, laid out as dump() would at this depth.
  void value(const nlohmann::json& value);
  /// A value already written as JSON text by the caller (compact writers only).
  void raw(std::string_view json_text);

 private:
  void beforeValue();
  void open(char bracket);
  void close(char bracket);
  void newline(std::size_t depth);

  std::string& out_;
  int indent_;
  std::vector<bool> empty_;  ///< per open container: nothing written in it yet
  bool after_key_ = false;
};

}  // namespace apfm
