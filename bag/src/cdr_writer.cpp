#include "apfm/bag/cdr_writer.h"

#include <limits>

#include "apfm/error.h"

namespace apfm::bag {

CdrWriter::CdrWriter(std::string& out) : out_(out) {
  out_.clear();
  // Representation identifier CDR_LE (0x0001, big-endian on the wire), then two option bytes.
  out_.append({'\x00', '\x01', '\x00', '\x00'});
}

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
