#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace apfm::bag::test {

/// A small CDR writer for the tests, written from the encoding rules (not from the reader):
/// little or big endian, XCDR1 (8-byte values aligned to 8) or XCDR2 (aligned to 4).
class CdrBuilder {
 public:
  CdrBuilder(bool big_endian, bool xcdr2) : big_(big_endian), xcdr2_(xcdr2) {
    const std::uint8_t id = xcdr2 ? (big_endian ? 0x06 : 0x07) : (big_endian ? 0x00 : 0x01);
    bytes_ = {std::byte{0}, std::byte{id}, std::byte{0}, std::byte{0}};
  }
  CdrBuilder& u32(std::uint32_t v) { return put(v); }
  CdrBuilder& i32(std::int32_t v) { return put(v); }
  CdrBuilder& f32(float v) { return put(v); }
  CdrBuilder& f64(double v) { return put(v); }
  CdrBuilder& str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    for (char c : s) bytes_.push_back(static_cast<std::byte>(c));
    bytes_.push_back(std::byte{0});
    return *this;
  }
  CdrBuilder& header(std::int32_t sec, std::uint32_t nsec, const std::string& frame) {
    return i32(sec).u32(nsec).str(frame);
  }
  const std::vector<std::byte>& bytes() const { return bytes_; }

 private:
  template <typename T>
  CdrBuilder& put(T v) {
    const std::size_t a = xcdr2_ && sizeof(T) > 4 ? 4 : sizeof(T);
    while ((bytes_.size() - 4) % a) bytes_.push_back(std::byte{0});
    std::byte b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T); ++i) bytes_.push_back(b[big_ ? sizeof(T) - 1 - i : i]);
    return *this;
  }
  bool big_, xcdr2_;
  std::vector<std::byte> bytes_;
};

/// A LaserScan of `ranges` (header stamp sec.nsec, range 0.1 to 10 m).
inline std::vector<std::byte> laserScanCdr(bool big_endian, bool xcdr2, std::int32_t sec,
                                           std::uint32_t nsec, float angle_min, float increment,
                                           const std::vector<float>& ranges) {
  CdrBuilder b(big_endian, xcdr2);
  b.header(sec, nsec, "base_scan").f32(angle_min);
  b.f32(angle_min + increment * static_cast<float>(ranges.size() - 1)).f32(increment);
  b.f32(0).f32(0.1f).f32(0.1f).f32(10.0f);
  b.u32(static_cast<std::uint32_t>(ranges.size()));
  for (float r : ranges) b.f32(r);
  b.u32(0);
  return b.bytes();
}

/// An Odometry at (x, y) heading yaw (rad).
std::vector<std::byte> odometryCdr(bool big_endian, bool xcdr2, std::int32_t sec,
                                   std::uint32_t nsec, double x, double y, double yaw);

}  // namespace apfm::bag::test
