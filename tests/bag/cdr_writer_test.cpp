#include "apfm/bag/cdr_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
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

// A block laid out as CDR would lay it out (structs whose size is a multiple of their widest
// field) is aligned once and copied as it is: the same bytes as writing it field by field.
TEST(CdrWriter, AlignedBytesAreTheSameAsFieldByField) {
  struct Record {
    double a;
    std::uint32_t b, c;
  };
  const Record records[] = {{1.25, 7, 8}, {-3.0, 9, 10}};
  std::string block, by_field;
  CdrWriter w_block(block);
  w_block.uint8(1);
  w_block.alignedBytes(alignof(double),
                       std::string_view(reinterpret_cast<const char*>(records), sizeof records));
  CdrWriter w_field(by_field);
  w_field.uint8(1);
  for (const Record& r : records) {
    w_field.float64(r.a);
    w_field.uint32(r.b);
    w_field.uint32(r.c);
  }
  EXPECT_EQ(bytesOf(block), bytesOf(by_field));
  EXPECT_EQ(block.size(), 4u + 8 + 2 * 16);  // uint8 at 4, padded to 12 (8 after the header)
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
