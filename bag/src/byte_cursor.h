#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <span>
#include <string>

namespace apfm::bag {

/// Little-endian reads of MCAP's primitives from a record's bytes. Every read is checked: one
/// past the end throws ByteCursor::End, so a length from the file is never trusted unchecked.
class ByteCursor {
 public:
  struct End {};

  explicit ByteCursor(std::span<const std::byte> bytes) : bytes_(bytes) {}

  std::size_t offset() const { return pos_; }
  std::size_t left() const { return bytes_.size() - pos_; }
  bool atEnd() const { return pos_ == bytes_.size(); }

  std::uint8_t u8() { return static_cast<std::uint8_t>(take(1)[0]); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  /// `n` bytes as a view into the record.
  std::span<const std::byte> take(std::uint64_t n) {
    if (n > left()) throw End{};
    auto s = bytes_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  /// A string: uint32 byte length, then the bytes.
  std::string string() {
    auto s = take(u32());
    return {reinterpret_cast<const char*>(s.data()), s.size()};
  }
  /// Bytes with a uint32 or uint64 length before them.
  std::span<const std::byte> bytes32() { return take(u32()); }
  std::span<const std::byte> bytes64() { return take(u64()); }
  /// A map<string, string>: uint32 byte length of the entries, then key, value pairs.
  std::map<std::string, std::string> stringMap() {
    ByteCursor entries(take(u32()));
    std::map<std::string, std::string> out;
    while (!entries.atEnd()) {
      std::string key = entries.string();
      out[std::move(key)] = entries.string();
    }
    return out;
  }

 private:
  std::uint64_t le(int n) {
    auto s = take(static_cast<std::uint64_t>(n));
    std::uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i)
      v = (v << 8) | std::to_integer<std::uint64_t>(s[static_cast<std::size_t>(i)]);
    return v;
  }

  std::span<const std::byte> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace apfm::bag
