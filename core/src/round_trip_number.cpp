#include "round_trip_number.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

namespace apfm {
namespace {

constexpr std::uint64_t kPow10[20] = {1ull,
                                      10ull,
                                      100ull,
                                      1000ull,
                                      10000ull,
                                      100000ull,
                                      1000000ull,
                                      10000000ull,
                                      100000000ull,
                                      1000000000ull,
                                      10000000000ull,
                                      100000000000ull,
                                      1000000000000ull,
                                      10000000000000ull,
                                      100000000000000ull,
                                      1000000000000000ull,
                                      10000000000000000ull,
                                      100000000000000000ull,
                                      1000000000000000000ull,
                                      10000000000000000000ull};
// GCC's and clang's 128-bit integer (__extension__: not ISO C++, which -Wpedantic would say).
__extension__ typedef unsigned __int128 U128;

constexpr std::uint64_t kLow17 = kPow10[16];   ///< the smallest 17-digit integer
constexpr std::uint64_t kHigh17 = kPow10[17];  ///< past the largest
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// floor(log10(v)) for v in [1e-3, 1e7), from comparisons with the doubles nearest the powers:
// off by one only next to 1e-3, 1e-2, 1e-1, which the caller corrects.
int decimalExponent(double v) {
  if (v >= 1.0) {
    if (v >= 1e3) return v >= 1e5 ? (v >= 1e6 ? 6 : 5) : (v >= 1e4 ? 4 : 3);
    return v >= 1e2 ? 2 : (v >= 10.0 ? 1 : 0);
  }
  return v >= 0.1 ? -1 : (v >= 0.01 ? -2 : -3);
}

// Writes positive `v` in [1e-3, 1e7) at `out` (room for 24 characters), returns the end.
char* writeSeventeenDigits(char* out, double v) {
  // v = m / 2^s exactly, with m < 2^53 and s in [30, 63] over this range.
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
  const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
  const int s = 1075 - static_cast<int>(bits >> 52);
  int d = decimalExponent(v);
  std::uint64_t n = 0;
  for (;;) {
    // n = v * 10^(16 - d) rounded half to even: m * 10^k < 2^53 * 2^64 fits 128 bits exactly.
    const U128 p = static_cast<U128>(m) * kPow10[16 - d];
    n = static_cast<std::uint64_t>(p >> s);
    const U128 rest = p & ((static_cast<U128>(1) << s) - 1);
    const U128 half = static_cast<U128>(1) << (s - 1);
    if (rest > half || (rest == half && (n & 1u) != 0)) ++n;
    if (n < kLow17) {
      --d;
    } else if (n >= kHigh17) {
      ++d;
    } else {
      break;
    }
  }
  char digits[17];
  std::uint64_t high = n / 100000000u;  // 9 digits
  std::uint64_t low = n % 100000000u;   // 8 digits
  for (int i = 15; i >= 9; i -= 2) {
    const std::size_t q = 2 * static_cast<std::size_t>(low % 100u);
    low /= 100u;
    digits[i] = kPairs[q];
    digits[i + 1] = kPairs[q + 1];
  }
  for (int i = 7; i >= 1; i -= 2) {
    const std::size_t q = 2 * static_cast<std::size_t>(high % 100u);
    high /= 100u;
    digits[i] = kPairs[q];
    digits[i + 1] = kPairs[q + 1];
  }
  digits[0] = static_cast<char>('0' + high);
  int last = 16;
  while (last > 0 && digits[last] == '0') --last;
  char* o = out;
  if (d >= 0) {
    for (int i = 0; i <= d; ++i) *o++ = digits[i];
    *o++ = '.';
    if (last > d) {
      for (int i = d + 1; i <= last; ++i) *o++ = digits[i];
    } else {
      *o++ = '0';  // "7.0", as nlohmann writes a double: a typed planner reads a float
    }
  } else {
    *o++ = '0';
    *o++ = '.';
    for (int i = -1; i > d; --i) *o++ = '0';
    for (int i = 0; i <= last; ++i) *o++ = digits[i];
  }
  return o;
}

}  // namespace

void appendRoundTripNumber(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[64];
  char* end = buffer;
  const double magnitude = std::fabs(value);
  if (magnitude >= 1e-3 && magnitude < 1e7) {
    if (value < 0.0) *end++ = '-';
    end = writeSeventeenDigits(end, magnitude);
  } else {
    end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, value);
  }
  out.append(buffer, static_cast<std::size_t>(end - buffer));
}

}  // namespace apfm
