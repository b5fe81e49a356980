#include "apfm/json_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <set>
#include <vector>

#include "apfm/atomic_file_writer.h"
#include "apfm/error.h"
#include "apfm/fifo_notice.h"
#include "apfm/input_files.h"
#include "apfm/quoted.h"
#include "apfm/reached_file.h"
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

/// Duplicate keys would otherwise pass silently (the last one winning). A second pass of SAX
/// events keeps the keys of every open object: nlohmann's callback parser, which could do it in
/// the same pass, scans the whole parent array at every object's end (quadratic: a room of 100k
/// obstacles took a minute).
class DuplicateKeyFinder : public nlohmann::json_sax<nlohmann::json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    keys_.emplace_back();
    return true;
  }
  bool key(string_t& k) override {
    if (!keys_.empty() && !keys_.back().insert(k).second) {
      duplicate_ = k;
      return false;  // the first one is enough
    }
    return true;
  }
  bool end_object() override {
    if (!keys_.empty()) keys_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }
  const std::string& duplicate() const { return duplicate_; }

 private:
  std::vector<std::set<std::string>> keys_;
  std::string duplicate_;
};

std::string firstDuplicateKey(const std::string& text) {
  DuplicateKeyFinder finder;
  nlohmann::json::sax_parse(text, &finder);
  return finder.duplicate();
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

namespace {

std::string readFileBounded(const std::string& path, std::size_t max_bytes, bool regular_only) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw Error(path + ": no such file");
  if (std::filesystem::is_directory(status)) throw Error(path + ": is a folder, not a file");
  const std::string limit = std::to_string(max_bytes >> 20) + " MiB";
  // A file the program reached on its own (listed, included) is opened without blocking: a FIFO
  // there is refused, not waited on for ever; one named on the command line is waited on, saying
  // so.
  if (!regular_only) FifoNotice::beforeOpening(path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (regular_only ? O_NONBLOCK : 0));
  if (fd < 0) throw Error(path + ": cannot be read: " + std::strerror(errno));
  InputFiles::note(path);
  struct stat st {};
  if (regular_only && (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))) {
    ::close(fd);
    throw Error(path + ": not a regular file (a FIFO, device or socket)");
  }
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw Error(path + ": the file is too large (" +
                std::to_string(static_cast<std::uint64_t>(st.st_size) >> 20) + " MiB; at most " +
                limit + ")");
  }
  // Read with the cap whatever the file is: a pipe, /dev/zero or a growing file has no size to
  // check first.
  std::string text;
  if (S_ISREG(st.st_mode)) text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw Error(path + ": read failed: " + why);
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      throw Error(path + ": the file is too large (more than " + limit + ")");
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace

std::string readTextFile(const std::string& path, std::size_t max_bytes) {
  return readFileBounded(path, max_bytes, false);
}

std::string readRegularFile(const std::string& path, std::size_t max_bytes) {
  return readFileBounded(path, max_bytes, true);
}

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw Error(source + ": the file is empty");
  }
  // nlohmann ends a document at a NUL byte: without this a valid document followed by NULs
  // would pass. JSON text holds no raw NUL anywhere (in strings it is written \u0000).
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    throw Error(source + ": " + textPosition(text, nul) + ": a NUL byte, not JSON text");
  }
  checkDepth(text, source);
  try {
    nlohmann::json doc = nlohmann::json::parse(text);
    if (const std::string duplicate = firstDuplicateKey(text); !duplicate.empty()) {
      throw Error(source + ": duplicate key " + quotedExcerpt(duplicate));
    }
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
                  ": number out of range: " + escapedExcerpt(token));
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
