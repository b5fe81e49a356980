#pragma once

#include <cstdint>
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

  void uint8(std::uint8_t value);
  void int32(std::int32_t value);
  void uint32(std::uint32_t value);
  void float32(float value);
  void float64(double value);
  void string(std::string_view value);
  /// A sequence's element count (the elements follow, written one by one).
  void sequenceLength(std::size_t count);
  void float32Sequence(std::span<const float> values);
  void float64Sequence(std::span<const double> values);

 private:
  void align(std::size_t size);
  template <typename T>
  void put(T value);

  std::string& out_;
};

}  // namespace apfm::bag
