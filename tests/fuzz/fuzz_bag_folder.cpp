#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "apfm/bag/bag_folder.h"
#include "apfm/bag/bag_run.h"
#include "apfm/error.h"

namespace {

namespace fs = std::filesystem;

// A bag folder whose metadata.yaml is the input, beside a real MCAP, a FIFO (which must never
// be waited on) and a link out of the folder (which must never be followed): the folder is
// opened and its run read.
const std::string& folder() {
  static const std::string dir = [] {
    const std::string d = "/dev/shm/apfm_fuzz_bag_" + std::to_string(::getpid());
    fs::remove_all(d);
    fs::create_directories(d);
    const std::string mcap =
        APFM_SAMPLES_DIR "/bags/rosbag2/rosbag2_tests/resources/mcap/cdr_test/cdr_test_0.mcap";
    fs::copy_file(mcap, d + "/a.mcap");
    fs::copy_file(mcap, d + "/cdr_test_0.mcap");
    ::mkfifo((d + "/pipe.mcap").c_str(), 0600);
    std::error_code ec;
    fs::create_symlink("/etc", d + "/etc", ec);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml = folder() + "/metadata.yaml";
  if (FILE* f = std::fopen(yaml.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  try {
    apfm::bag::BagFolder bag(folder());
    (void)apfm::bag::readBagRun(bag, {}, folder());
  } catch (const apfm::Error&) {
  }
  return 0;
}
