#include "apfm/json_file.h"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "apfm/atomic_file_writer.h"
#include "apfm/error.h"
#include "json_depth.h"
#include "text_position.h"

namespace apfm {
namespace {

constexpr int kMaxDepth = kMaxJsonDepth;

void checkDepth(const std::string& text, const std::string& source) {
  const std::size_t at = firstTooDeep(text, kMaxDepth);
  if (at != std::string::npos) {
    throw Error(source + ": " + textPosition(text, at) + ": nested deeper than " +
                std::to_string(kMaxDepth) + " levels");
  }
}

/// "Infinity", "-Infinity" or "NaN" when the literal nlohmann stopped at (`at`, the last byte it
/// read) is one of them, else "".
std::string nonJsonNumber(const std::string& text, std::size_t at) {
  std::size_t start = at;
  while (start > 0 && std::isalpha(static_cast<unsigned char>(text[start - 1]))) --start;
  if (start > 0 && text[start - 1] == '-') --start;
  for (const char* token : {"-Infinity", "Infinity", "NaN", "-NaN"}) {
    if (text.compare(start, std::strlen(token), token) == 0) return token;
  }
  return {};
}

}  // namespace

std::string readTextFile(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw Error(path + ": no such file");
  if (std::filesystem::is_directory(status)) throw Error(path + ": is a folder, not a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes) {
    throw Error(path + ": the file is too large (" + std::to_string(size >> 20) + " MiB; at most " +
                std::to_string(max_bytes >> 20) + " MiB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be read: " + std::strerror(errno));
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw Error(path + ": read failed");
  return buf.str();
}

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw Error(source + ": the file is empty");
  }
  checkDepth(text, source);
  // Duplicate keys would otherwise pass silently (the last one winning); the callback keeps the
  // keys of every open object and refuses a repeat.
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  auto callback = [&](int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start) {
      keys.emplace_back();
    } else if (event == E::object_end) {
      if (!keys.empty()) keys.pop_back();
    } else if (event == E::key && !keys.empty()) {
      const std::string& k = parsed.get_ref<const std::string&>();
      if (!keys.back().insert(k).second && duplicate.empty()) duplicate = k;
    }
    return true;
  };
  try {
    nlohmann::json doc = nlohmann::json::parse(text, callback, /*allow_exceptions=*/true);
    if (!duplicate.empty()) throw Error(source + ": duplicate key '" + duplicate + "'");
    return doc;
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    // nlohmann's text starts "[json.exception.parse_error.101] parse error at line 1, column 2: ";
    // keep only its explanation after the position it gives.
    const auto colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    const std::size_t at = e.byte == 0 ? 0 : e.byte - 1;
    if (const std::string token = nonJsonNumber(text, at); !token.empty()) {
      what = token +
             " is not JSON: JSON has no infinity or NaN (Python's json.dumps writes them); "
             "a beam with no return is written as null";
    }
    throw Error(source + ": " + textPosition(text, at) + ": " + what);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond double's range ("1e999"): nlohmann gives no position, only the token,
    // so the place is where that token first appears.
    const std::string what = e.what();
    const auto q1 = what.find('\'');
    const auto q2 = q1 == std::string::npos ? q1 : what.find('\'', q1 + 1);
    if (q2 != std::string::npos) {
      const std::string token = what.substr(q1 + 1, q2 - q1 - 1);
      const auto at = text.find(token);
      throw Error(source + ": " + textPosition(text, at == std::string::npos ? 0 : at) +
                  ": number out of range: " + token);
    }
    throw Error(source + ": number out of range");
  }
}

nlohmann::json readJsonFile(const std::string& path) {
  return parseJsonText(readTextFile(path), path);
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  AtomicFileWriter file(path);
  file.append(content);
  file.commit();
}

}  // namespace apfm
