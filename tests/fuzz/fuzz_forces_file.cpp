#include <cstddef>
#include <cstdint>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "fuzz_input_file.h"

// Any input must end in a result or an apfm::Error; anything else (a crash, a sanitizer report,
// another exception escaping) is a finding.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)apfm::readForcesFile(apfm::fuzz::writeInput(data, size));
  } catch (const apfm::Error&) {
  }
  return 0;
}
