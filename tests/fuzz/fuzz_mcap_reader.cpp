#include "apfm/bag/bag_run.h"
#include "apfm/bag/mcap_reader.h"
#include "apfm/bag/mcap_recording.h"
#include "fuzz_input_file.h"

namespace {

// The whole MCAP path: open (footer, summary or linear scan), every message of every topic,
// then a bag's run or our recording from the same bytes.
int readMcap(const std::string& path) {
  apfm::bag::McapReader mcap(path);
  const auto& info = mcap.info();
  std::vector<bool> all(info.topics.size(), true);
  std::size_t bytes = 0;
  mcap.readMessages(
      all, [&](const apfm::bag::BagMessage& m) { bytes += m.data.size(); }, {}, nullptr);
  if (apfm::bag::isMcapRecording(mcap)) {
    (void)apfm::bag::readMcapRecording(mcap, path);
  } else {
    apfm::bag::McapReader again(path);
    (void)apfm::bag::readBagRun(again, {}, path);
    // The plotter's reading: the same messages into the compact scan store.
    apfm::bag::McapReader compact(path);
    const apfm::Run run = apfm::bag::readBagRun(compact, {}, path, {}, nullptr, true);
    apfm::Frame scratch;
    for (std::size_t i = 0; i < run.frames.size(); ++i)
      bytes += run.frameAt(i, scratch).scan->size();
  }
  return static_cast<int>(bytes & 1);
}

}  // namespace

APFM_FUZZ_READER(readMcap)
