// A Gazebo world's text through the whole import: the bounds at the entrance, then libsdformat
// and the project's reader in their dlopen'ed module. Any text must end in a room or an
// apfm::Error; a crash, a sanitizer report, a hang or another exception is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "apfm/error.h"
#include "apfm/sim/world_importer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/dev/shm/apfm_fuzz_" + std::to_string(::getpid()) + ".sdf";
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  try {
    (void)apfm::sim::importWorld(path, apfm::Parameters{});
  } catch (const apfm::Error&) {
  }
  return 0;
}
