#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace apfm::bag {

/// Reads a ROS 2 message serialized as CDR: the 4-byte encapsulation header (little or big
/// endian; XCDR1 `CDR_*` or XCDR2 `CDR2_*`, plain or delimited), then primitives aligned to their
/// size from the end of the header, except that XCDR2 aligns 8-byte values to 4. Every read is
/// checked against the buffer: a short buffer or a sequence length larger than what is left
/// throws CdrReader::Short, so no allocation ever follows an unchecked length.
class CdrReader {
 public:
  /// Thrown when the message is shorter than its contents say.
  struct Short {
    std::size_t offset;  ///< byte offset (from the message's start) of the read that failed
  };

  /// Reads the encapsulation header; throws Short on fewer than 4 bytes and
  /// std::invalid_argument on a representation it does not know (parameter lists).
  explicit CdrReader(std::span<const std::byte> data);

  bool bigEndian() const { return big_endian_; }
  bool xcdr2() const { return xcdr2_; }
  /// Bytes consumed so far, the header included.
  std::size_t offset() const { return pos_; }

  std::uint8_t u8();
  std::uint16_t u16();
  std::int32_t i32();
  std::uint32_t u32();
  std::uint64_t u64();
  float f32();
  double f64();
  /// A CDR string (length with its terminating NUL, then the bytes).
  std::string string();
  /// A sequence length, checked against `element_size` bytes per element left in the buffer.
  std::uint32_t sequenceLength(std::size_t element_size);
  /// A float32 sequence: length, then the values.
  /// Throws std::invalid_argument for more than `max_count` elements, before allocating.
  void f32Sequence(std::vector<float>& out,
                   std::size_t max_count = std::numeric_limits<std::uint32_t>::max());
  void f64Sequence(std::vector<double>& out);
  /// Reads a DHEADER where XCDR2 delimited encoding puts one before a struct or a sequence of
  /// non-primitive elements (nothing in plain encodings).
  void delimiter();
  /// Skips `n` bytes.
  void skip(std::size_t n);
  /// Skips an array of `n` float64 values (a covariance), aligned as f64() aligns: what `n`
  /// calls of f64() would consume, at once.
  void skipF64s(std::size_t n);

 private:
  void align(std::size_t size);
  void need(std::size_t n) const;
  template <typename T>
  T read();

  std::span<const std::byte> data_;
  std::size_t pos_ = 4;
  bool big_endian_ = false;
  bool xcdr2_ = false;
  bool delimited_ = false;
};

}  // namespace apfm::bag
