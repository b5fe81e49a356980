#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace apfm::bag::test {

/// A test's own reading of an MCAP file's records (no use of the library's reader): each
/// record's opcode, where it starts and its content.
struct McapRecord {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;
  std::string content;
};

inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

template <typename T>
T le(const std::string& bytes, std::size_t at) {
  T value = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    value |=
        static_cast<T>(static_cast<T>(static_cast<unsigned char>(bytes.at(at + i))) << (8 * i));
  }
  return value;
}

/// The records of `bytes` from `from` to `to` (default: between the opening and the closing
/// magic), in file order.
inline std::vector<McapRecord> records(const std::string& bytes, std::size_t from = 8,
                                       std::size_t to = std::string::npos) {
  if (to == std::string::npos) to = bytes.size() - 8;
  std::vector<McapRecord> out;
  std::size_t at = from;
  while (at + 9 <= to) {
    McapRecord r;
    r.opcode = static_cast<std::uint8_t>(bytes[at]);
    r.offset = at;
    const auto length = le<std::uint64_t>(bytes, at + 1);
    r.content = bytes.substr(at + 9, length);
    out.push_back(r);
    at += 9 + length;
  }
  return out;
}

/// A length-prefixed string at `at` in `content`; `at` moves past it.
inline std::string str(const std::string& content, std::size_t& at) {
  const auto n = le<std::uint32_t>(content, at);
  std::string s = content.substr(at + 4, n);
  at += 4 + n;
  return s;
}

}  // namespace apfm::bag::test
