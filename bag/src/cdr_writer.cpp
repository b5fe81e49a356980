#include "apfm/bag/cdr_writer.h"

#include <bit>
#include <cstring>
#include <limits>

#include "apfm/error.h"

namespace apfm::bag {
namespace {

// The encapsulation header's length: alignment counts from its end.
constexpr std::size_t kHeaderBytes = 4;

static_assert(std::endian::native == std::endian::little,
              "the CDR writer copies values as they lie in memory, little endian");

}  // namespace

CdrWriter::CdrWriter(std::string& out) : out_(out) {
  out_.clear();
  // Representation identifier CDR_LE (0x0001, big-endian on the wire), then two option bytes.
  out_.append({'\x00', '\x01', '\x00', '\x00'});
}

void CdrWriter::align(std::size_t size) {
  const std::size_t pos = out_.size() - kHeaderBytes;
  const std::size_t pad = (size - pos % size) % size;
  if (pad != 0) out_.append(pad, '\0');
}

template <typename T>
void CdrWriter::put(T value) {
  align(sizeof(T));
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out_.append(bytes, sizeof(T));
}

void CdrWriter::uint8(std::uint8_t value) { put(value); }
void CdrWriter::int32(std::int32_t value) { put(value); }
void CdrWriter::uint32(std::uint32_t value) { put(value); }
void CdrWriter::float32(float value) { put(value); }
void CdrWriter::float64(double value) { put(value); }

void CdrWriter::sequenceLength(std::size_t count) {
  if (count > std::numeric_limits<std::uint32_t>::max()) {
    throw Error("CDR: a sequence of " + std::to_string(count) + " elements is too long");
  }
  uint32(static_cast<std::uint32_t>(count));
}

void CdrWriter::string(std::string_view value) {
  sequenceLength(value.size() + 1);
  out_.append(value);
  out_.push_back('\0');
}

void CdrWriter::float32Sequence(std::span<const float> values) {
  sequenceLength(values.size());
  if (values.empty()) return;
  align(sizeof(float));
  out_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
}

void CdrWriter::float64Sequence(std::span<const double> values) {
  sequenceLength(values.size());
  if (values.empty()) return;
  align(sizeof(double));
  out_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
}

}  // namespace apfm::bag
