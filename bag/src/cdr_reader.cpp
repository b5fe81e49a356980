#include "apfm/bag/cdr_reader.h"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace apfm::bag {

CdrReader::CdrReader(std::span<const std::byte> data) : data_(data) {
  if (data.size() < 4) throw Short{0};
  // The representation identifier is big endian in the first two bytes; options follow.
  const unsigned id =
      (std::to_integer<unsigned>(data[0]) << 8) | std::to_integer<unsigned>(data[1]);
  switch (id) {
    case 0x0000:
      big_endian_ = true;
      break;  // CDR_BE
    case 0x0001:
      break;  // CDR_LE
    // XCDR2 as RTPS numbers it (XTypes 1.3, 7.6.3.1.2), and as XTypes 1.2's table did.
    case 0x0006:
    case 0x0010:
      big_endian_ = true;
      xcdr2_ = true;
      break;  // CDR2_BE
    case 0x0007:
    case 0x0011:
      xcdr2_ = true;
      break;  // CDR2_LE
    case 0x0008:
    case 0x0014:
      big_endian_ = true;
      xcdr2_ = true;
      delimited_ = true;
      break;  // D_CDR2_BE
    case 0x0009:
    case 0x0015:
      xcdr2_ = true;
      delimited_ = true;
      break;  // D_CDR2_LE
    default:
      throw std::invalid_argument("CDR representation 0x" + std::to_string(id) +
                                  " (parameter lists) is not supported");
  }
}

void CdrReader::need(std::size_t n) const {
  if (n > data_.size() - pos_) throw Short{pos_};
}

void CdrReader::align(std::size_t size) {
  // XCDR2 caps alignment at 4; offsets count from the end of the encapsulation header.
  const std::size_t a = xcdr2_ && size > 4 ? 4 : size;
  const std::size_t rel = pos_ - 4;
  const std::size_t pad = (a - rel % a) % a;
  need(pad);
  pos_ += pad;
}

template <typename T>
T CdrReader::read() {
  align(sizeof(T));
  need(sizeof(T));
  T value;
  std::memcpy(&value, data_.data() + pos_, sizeof(T));
  pos_ += sizeof(T);
  if (big_endian_ != (std::endian::native == std::endian::big)) {
    if constexpr (sizeof(T) > 1) {
      using U =
          std::conditional_t<sizeof(T) == 2, std::uint16_t,
                             std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>;
      U bits;
      std::memcpy(&bits, &value, sizeof(T));
      if constexpr (sizeof(T) == 2) bits = static_cast<U>(__builtin_bswap16(bits));
      if constexpr (sizeof(T) == 4) bits = __builtin_bswap32(bits);
      if constexpr (sizeof(T) == 8) bits = __builtin_bswap64(bits);
      std::memcpy(&value, &bits, sizeof(T));
    }
  }
  return value;
}

std::uint8_t CdrReader::u8() { return read<std::uint8_t>(); }
std::uint16_t CdrReader::u16() { return read<std::uint16_t>(); }
std::int32_t CdrReader::i32() { return read<std::int32_t>(); }
std::uint32_t CdrReader::u32() { return read<std::uint32_t>(); }
std::uint64_t CdrReader::u64() { return read<std::uint64_t>(); }
float CdrReader::f32() { return read<float>(); }
double CdrReader::f64() { return read<double>(); }

std::string CdrReader::string() {
  const std::uint32_t n = sequenceLength(1);
  std::string s(reinterpret_cast<const char*>(data_.data() + pos_), n);
  pos_ += n;
  // The length counts the terminating NUL, which is not part of the text.
  if (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

std::uint32_t CdrReader::sequenceLength(std::size_t element_size) {
  const std::uint32_t n = u32();
  if (element_size > 0 && n > (data_.size() - pos_) / element_size) throw Short{pos_};
  return n;
}

void CdrReader::f32Sequence(std::vector<float>& out, std::size_t max_count) {
  const std::uint32_t n = sequenceLength(4);
  // Refused from the length alone: nothing is allocated for a count past the bound.
  if (n > max_count) {
    throw std::invalid_argument("a sequence of " + std::to_string(n) + " floats, more than the " +
                                std::to_string(max_count) + " allowed");
  }
  out.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) out[i] = f32();
}

void CdrReader::f64Sequence(std::vector<double>& out) {
  const std::uint32_t n = u32();
  // Alignment padding of at most 4 bytes precedes the first element.
  if (n > 0) {
    align(8);
    if (n > (data_.size() - pos_) / 8) throw Short{pos_};
  }
  out.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) out[i] = f64();
}

void CdrReader::delimiter() {
  if (delimited_) (void)u32();
}

void CdrReader::skipF64s(std::size_t n) {
  if (n == 0) return;
  // The first value is aligned; the rest follow it without padding.
  align(sizeof(double));
  skip(n * sizeof(double));
}

void CdrReader::skip(std::size_t n) {
  need(n);
  pos_ += n;
}

}  // namespace apfm::bag
