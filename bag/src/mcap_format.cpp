#include "mcap_format.h"

#include <zlib.h>

#include <algorithm>
#include <limits>

namespace apfm::bag::mcap {

std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t crc) {
  uLong value = crc;
  // zlib takes at most a uInt at a time.
  constexpr std::size_t kMaxPiece = std::numeric_limits<uInt>::max();
  while (!bytes.empty()) {
    const std::size_t n = std::min(bytes.size(), kMaxPiece);
    value = ::crc32(value, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(n));
    bytes = bytes.subspan(n);
  }
  return static_cast<std::uint32_t>(value);
}

}  // namespace apfm::bag::mcap
