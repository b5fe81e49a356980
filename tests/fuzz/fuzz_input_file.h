#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "apfm/error.h"

namespace apfm::fuzz {

/// The readers take paths, as users give them: each input goes through a real file in memory
/// backed /dev/shm so the whole reading path (size checks, BOM, parsing) is fuzzed.
inline std::string writeInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/dev/shm/apfm_fuzz_" + std::to_string(::getpid()) + ".json";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace apfm::fuzz

// One fuzz target per reader: any input must end in a result or an apfm::Error; anything else
// (a crash, a sanitizer report, another exception escaping) is a finding.
#define APFM_FUZZ_READER(reader)                                                   \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    try {                                                                          \
      (void)reader(apfm::fuzz::writeInput(data, size));                            \
    } catch (const apfm::Error&) {                                                 \
    }                                                                              \
    return 0;                                                                      \
  }
