#include "mcap_format.h"

#include <libdeflate.h>
#include <zlib.h>

#include <limits>

#include "apfm/error.h"

namespace apfm::bag::mcap {

std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t crc) {
  return libdeflate_crc32(crc, bytes.data(), bytes.size());
}

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  return crc32(std::as_bytes(std::span(bytes.data(), bytes.size())), crc);
}

std::uint32_t crc32Combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t length_b) {
  return static_cast<std::uint32_t>(::crc32_combine(crc_a, crc_b, static_cast<z_off_t>(length_b)));
}

namespace {

template <typename T>
void putLe(std::string& out, T value) {
  char bytes[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    bytes[i] = static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xFF);
  }
  out.append(bytes, sizeof(T));
}

}  // namespace

void putU8(std::string& out, std::uint8_t v) { out.push_back(static_cast<char>(v)); }
void putU16(std::string& out, std::uint16_t v) { putLe(out, v); }
void putU32(std::string& out, std::uint32_t v) { putLe(out, v); }
void putU64(std::string& out, std::uint64_t v) { putLe(out, v); }

std::uint32_t length32(std::size_t n, std::string_view what) {
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    throw Error(std::string(what) + " is longer than MCAP allows");
  }
  return static_cast<std::uint32_t>(n);
}

void putString(std::string& out, std::string_view s) {
  putU32(out, length32(s.size(), "a string"));
  out.append(s);
}

void appendRecord(std::string& out, Opcode opcode, std::string_view content) {
  putU8(out, static_cast<std::uint8_t>(opcode));
  putU64(out, content.size());
  out.append(content);
}

}  // namespace apfm::bag::mcap
