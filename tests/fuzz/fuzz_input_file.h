#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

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
