#include "cdr_builder.h"

#include <cmath>

namespace apfm::bag::test {

std::vector<std::byte> odometryCdr(bool big_endian, bool xcdr2, std::int32_t sec,
                                   std::uint32_t nsec, double x, double y, double yaw) {
  CdrBuilder b(big_endian, xcdr2);
  b.header(sec, nsec, "odom").str("base_link");
  b.f64(x).f64(y).f64(0).f64(0).f64(0).f64(std::sin(yaw / 2)).f64(std::cos(yaw / 2));
  for (int i = 0; i < 36; ++i) b.f64(0);
  b.f64(0.1).f64(0).f64(0).f64(0).f64(0).f64(0.2);
  for (int i = 0; i < 36; ++i) b.f64(0);
  return b.bytes();
}

}  // namespace apfm::bag::test
