#include "apfm/bag/cdr_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

namespace apfm::bag {
namespace {

std::vector<unsigned> bytesOf(const std::string& s) {
  std::vector<unsigned> out;
  for (const char c : s) out.push_back(static_cast<unsigned char>(c));
  return out;
}

// Offsets below count from the start of the buffer; alignment counts from the end of the
// 4-byte encapsulation header, so an 8-byte value after a 4-byte one starts at 4 + 8.
TEST(CdrWriter, AlignsEachValueOnItsSizeAfterTheHeader) {
  std::string out = "left over";
  CdrWriter w(out);
  w.int32(-2);
  w.float64(1.5);
  w.uint8(7);
  w.string("ab");
  const std::vector<unsigned> want = {
      0x00, 0x01, 0x00, 0x00,                          // CDR_LE, no options
      0xFE, 0xFF, 0xFF, 0xFF,                          // int32 -2
      0x00, 0x00, 0x00, 0x00,                          // pad to 8
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF8, 0x3F,  // float64 1.5
      0x07,                                            // uint8
      0x00, 0x00, 0x00,                                // pad to 4
      0x03, 0x00, 0x00, 0x00, 'a',  'b',  0x00,        // string: length counts the NUL
  };
  EXPECT_EQ(bytesOf(out), want);
}

TEST(CdrWriter, SequencesAreACountThenTheAlignedElements) {
  std::string out;
  CdrWriter w(out);
  w.uint8(1);
  const double values[] = {2.0, -0.0};
  w.float64Sequence(values);
  w.float32Sequence({});
  const float inf[] = {std::numeric_limits<float>::infinity()};
  w.float32Sequence(inf);
  ASSERT_EQ(out.size(), 4u + 4 + 4 + 16 + 4 + 4 + 4);
  std::uint32_t count = 0;
  std::memcpy(&count, out.data() + 8, 4);  // uint8 at 4, count aligned to 4 -> 8
  EXPECT_EQ(count, 2u);
  double second = 1.0;
  std::memcpy(&second, out.data() + 12 + 8, 8);  // elements aligned to 8 from 4 -> 12
  EXPECT_TRUE(std::signbit(second));
  std::memcpy(&count, out.data() + 28, 4);  // the empty sequence: a count, no padding after
  EXPECT_EQ(count, 0u);
  float last = 0.0f;
  std::memcpy(&last, out.data() + 36, 4);
  EXPECT_EQ(last, std::numeric_limits<float>::infinity());
}

}  // namespace
}  // namespace apfm::bag
