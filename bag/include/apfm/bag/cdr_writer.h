#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

namespace apfm::bag {

/// Serializes one ROS 2 message as CDR the way ROS 2 Humble's default middleware writes it:
/// the 4-byte encapsulation header of plain CDR little endian (00 01 00 00), then the fields in
/// order, each primitive aligned to its own size (XCDR1: 8-byte values on 8 bytes) counted from
/// the end of that header. Strings are a uint32 length that counts the terminating NUL, the
/// bytes and the NUL; sequences are a uint32 element count, then the elements.
class CdrWriter {
 public:
  /// Starts a message in `out` (cleared; its capacity is kept, so one buffer serves many).
  explicit CdrWriter(std::string& out);

  // Inline: a solved bag writes hundreds of millions of fields.
  void uint8(std::uint8_t value) { put(value); }
  void int32(std::int32_t value) { put(value); }
  void uint32(std::uint32_t value) { put(value); }
  void float32(float value) { put(value); }
  void float64(double value) { put(value); }
  void string(std::string_view value);
  /// A sequence's element count (the elements follow, written one by one).
  void sequenceLength(std::size_t count);
  void float32Sequence(std::span<const float> values);
  void float64Sequence(std::span<const double> values);
  /// Bytes laid out as CDR lays them out from a multiple of `alignment` (a power of two), such as
  /// a run of structs whose size is a multiple of their largest field: aligned once, then copied
  /// in one piece instead of field by field.
  void alignedBytes(std::size_t alignment, std::string_view bytes) {
    align(alignment);
    out_.append(bytes);
  }

 private:
  /// Bytes of the encapsulation header: alignment counts from its end.
  static constexpr std::size_t kHeaderBytes = 4;

  /// Zero bytes up to the next multiple of `size` (a power of two) after the header.
  void align(std::size_t size) {
    // (-position) mod size, the position counted from the header's end.
    const std::size_t pad = (kHeaderBytes - out_.size()) & (size - 1);
    if (pad != 0) out_.append(pad, '\0');
  }
  template <typename T>
  void put(T value) {
    static_assert(std::endian::native == std::endian::little,
                  "the CDR writer copies values as they lie in memory, little endian");
    align(sizeof(T));
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }

  std::string& out_;
};

}  // namespace apfm::bag
