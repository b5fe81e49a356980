#include <cstring>
#include <string>
#include <vector>

#include "apfm/bag/bag_run.h"
#include "apfm/bag/mcap_reader.h"
#include "apfm/error.h"
#include "fuzz_input_file.h"

namespace {

// A valid MCAP of one chunk of two scans whose summary's chunk indexes come from the input:
// each 24 input bytes are one index (offset and length relative to the chunk, start time), so
// that indexes repeat, overlap, point inside records or past the file. Reading must end in a
// run or an apfm::Error, and never hand out more messages than the file holds (a repeated
// index read twice would).
std::string le(std::uint64_t v, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
  return out;
}
std::string str(const std::string& s) { return le(s.size(), 4) + s; }
std::string record(int op, const std::string& content) {
  return std::string(1, static_cast<char>(op)) + le(content.size(), 8) + content;
}

std::string laserScan(std::uint32_t sec) {
  std::string cdr("\x00\x01\x00\x00", 4);
  cdr += le(sec, 4) + le(0, 4) + str(std::string("l\0", 2)).substr(0, 6);
  cdr += std::string(2, '\0');  // align to 4
  const float values[] = {-1.0f, 1.0f, 0.5f, 0.0f, 0.0f, 0.1f, 10.0f};
  for (float v : values) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    cdr += le(bits, 4);
  }
  cdr += le(3, 4);
  const float one = 1.0f;
  std::uint32_t bits;
  std::memcpy(&bits, &one, 4);
  for (int i = 0; i < 3; ++i) cdr += le(bits, 4);
  return cdr + le(0, 4);
}

std::string mcapWithIndexes(const std::uint8_t* data, std::size_t size) {
  const std::string channel =
      record(0x03, le(1, 2) + str("sensor_msgs/msg/LaserScan") + str("ros2msg") + str("")) +
      record(0x04, le(1, 2) + le(1, 2) + str("/scan") + str("cdr") + le(0, 4));
  std::string records = channel;
  for (std::uint32_t i = 0; i < 2; ++i) {
    records += record(0x05, le(1, 2) + le(0, 4) + le(i, 8) + le(i, 8) + laserScan(i));
  }
  std::string file("\x89MCAP0\r\n", 8);
  file += record(0x01, str("ros2") + str("fuzz"));
  const std::uint64_t chunk_at = file.size();
  file += record(0x06, le(0, 8) + le(1, 8) + le(records.size(), 8) + le(0, 4) + str("") +
                           le(records.size(), 8) + records);
  const std::uint64_t chunk_length = file.size() - chunk_at;
  file += record(0x0F, le(0, 4));
  const std::uint64_t summary_at = file.size();
  file += channel;
  file += record(0x0B, le(2, 8) + le(1, 2) + le(1, 4) + le(0, 4) + le(0, 4) + le(1, 4) + le(0, 8) +
                           le(1, 8) + le(10, 4) + le(1, 2) + le(2, 8));
  for (std::size_t k = 0; k + 24 <= size && k < 24 * 4096; k += 24) {
    std::uint64_t v[3];
    std::memcpy(v, data + k, 24);
    // Near the real chunk most of the time, anywhere sometimes.
    const std::uint64_t offset = (v[0] & 1) ? v[0] >> 1 : chunk_at + (v[0] >> 1) % 64 - 32;
    const std::uint64_t length = (v[1] & 1) ? v[1] >> 1 : chunk_length + (v[1] >> 1) % 64 - 32;
    file += record(0x08, le(v[2], 8) + le(v[2], 8) + le(offset, 8) + le(length, 8) + le(10, 4) +
                             le(1, 2) + le(0, 8) + le(0, 8) + str("") + le(0, 8) + le(0, 8));
  }
  file += record(0x02, le(summary_at, 8) + le(0, 8) + le(0, 4));
  return file + std::string("\x89MCAP0\r\n", 8);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = mcapWithIndexes(data, size);
  const std::string path =
      apfm::fuzz::writeInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  try {
    apfm::bag::McapReader mcap(path);
    std::vector<bool> all(mcap.info().topics.size(), true);
    std::size_t messages = 0;
    mcap.readMessages(
        all, [&](const apfm::bag::BagMessage&) { ++messages; }, {}, nullptr);
    if (messages > 2) std::abort();  // a chunk read more than once
    apfm::bag::McapReader again(path);
    const apfm::Run run = apfm::bag::readBagRun(again, {}, path);
    if (run.frames.size() > 2) std::abort();
  } catch (const apfm::Error&) {
  }
  return 0;
}
