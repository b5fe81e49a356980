#include <cstddef>
#include <cstdint>
#include <span>

#include "apfm/bag/bag_run.h"
#include "apfm/bag/ros_messages.h"

// Every decoder on the same bytes: each must return or throw CdrError, nothing else.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  using namespace apfm::bag;
  try {
    (void)scanFromMessage(decodeLaserScan(bytes));
  } catch (const CdrError&) {
  }
  try {
    (void)decodeOdometry(bytes);
  } catch (const CdrError&) {
  }
  try {
    (void)decodeTwist(bytes);
  } catch (const CdrError&) {
  }
  try {
    (void)decodeTfMessage(bytes);
  } catch (const CdrError&) {
  }
  try {
    (void)decodePoseStamped(bytes);
  } catch (const CdrError&) {
  }
  try {
    (void)decodeFields(bytes, false);
  } catch (const CdrError&) {
  }
  try {
    (void)decodeFields(bytes, true);
  } catch (const CdrError&) {
  }
  return 0;
}
