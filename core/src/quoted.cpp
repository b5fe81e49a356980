#include "apfm/quoted.h"

#include <cstdio>
#include <string>
#include <vector>

namespace apfm {

std::string escapedExcerpt(std::string_view text, std::size_t max_bytes) {
  const std::string_view shown = text.substr(0, max_bytes);
  std::string out;
  out.reserve(shown.size() + 2);
  for (const char ch : shown) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  if (text.size() > shown.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string quotedExcerpt(std::string_view text, std::size_t max_bytes) {
  return "'" + escapedExcerpt(text, max_bytes) + "'";
}

std::string joinedList(const std::vector<std::string>& items, std::size_t max_bytes) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0 && out.size() + items[i].size() > max_bytes) {
      return out + ", ... and " + std::to_string(items.size() - i) + " more";
    }
    out += (i ? ", " : "") + items[i];
  }
  return out;
}

std::string cutLine(std::string_view line, std::size_t max_bytes) {
  if (line.size() <= max_bytes) return std::string(line);
  // Not inside a UTF-8 sequence: back to the start of the character.
  std::size_t end = max_bytes;
  while (end > 0 && (static_cast<unsigned char>(line[end]) & 0xC0) == 0x80) --end;
  return std::string(line.substr(0, end)) + "... (" + std::to_string(line.size() - end) +
         " more characters)";
}

}  // namespace apfm
