#include "apfm/bag/bag_run.h"
#include "apfm/bag/sqlite_bag_reader.h"
#include "fuzz_input_file.h"

namespace {

// A database file from the fuzzer's bytes: its tables, every message, then a bag's run.
int readDb3(const std::string& path) {
  apfm::bag::SqliteBagReader db(path, path, false);
  std::vector<bool> all(db.info().topics.size(), true);
  std::size_t bytes = 0;
  db.readMessages(
      all, [&](const apfm::bag::BagMessage& m) { bytes += m.data.size(); }, {}, nullptr);
  (void)apfm::bag::readBagRun(db, {}, path);
  return static_cast<int>(bytes & 1);
}

}  // namespace

APFM_FUZZ_READER(readDb3)
