#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>

#include "apfm/bag/run_reader.h"
#include "apfm/bag/storage.h"
#include "apfm/error.h"

namespace apfm::bag {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> bagFolders() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(APFM_SAMPLES_DIR "/bags/rosbag2")) {
    if (e.path().filename() == "metadata.yaml") out.push_back(e.path().parent_path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<fs::path> storageFiles() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(APFM_SAMPLES_DIR "/bags/rosbag2")) {
    const auto ext = e.path().extension();
    if (ext == ".db3" || ext == ".mcap") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Rosbag2Samples, EveryFolderInspectsAsItsMetadataSays) {
  const auto folders = bagFolders();
  ASSERT_GE(folders.size(), 20u);
  for (const fs::path& folder : folders) {
    SCOPED_TRACE(folder.string());
    const YAML::Node info =
        YAML::LoadFile((folder / "metadata.yaml").string())["rosbag2_bagfile_information"];
    std::string warning;
    const auto bag = inspectBag(folder.string(), &warning);
    ASSERT_TRUE(bag);
    EXPECT_EQ(warning, "");
    EXPECT_EQ(bag->storage, info["storage_identifier"].as<std::string>());
    EXPECT_EQ(bag->messages, info["message_count"].as<std::uint64_t>());
    EXPECT_EQ(bag->files.size(), info["relative_file_paths"].size());
    std::map<std::string, std::pair<std::string, std::uint64_t>> expected;
    for (const YAML::Node& t : info["topics_with_message_count"]) {
      expected[t["topic_metadata"]["name"].as<std::string>()] = {
          t["topic_metadata"]["type"].as<std::string>(), t["message_count"].as<std::uint64_t>()};
    }
    std::map<std::string, std::pair<std::string, std::uint64_t>> got;
    for (const TopicInfo& t : bag->topics) got[t.name] = {t.type, t.count};
    // A topic with no messages may be absent from an MCAP file's channels.
    for (auto it = expected.begin(); it != expected.end();) {
      it = it->second.second == 0 && !got.count(it->first) ? expected.erase(it) : std::next(it);
    }
    EXPECT_EQ(got, expected);
    // No start time check: rosbag2's test suite hand-wrote some of these metadata files, and
    // four (convert_a, wbag, rewriter_a in mcap; wbag in sqlite3) disagree with their files.
  }
}

TEST(Rosbag2Samples, EveryStorageFileIsToldByItsBytesAndReads) {
  for (const fs::path& file : storageFiles()) {
    SCOPED_TRACE(file.string());
    const Storage s = detectStorage(file.string());
    EXPECT_EQ(s, file.extension() == ".db3" ? Storage::kSqlite : Storage::kMcap);
    const auto bag = inspectBag(file.string());
    ASSERT_TRUE(bag);
    std::uint64_t sum = 0;
    for (const TopicInfo& t : bag->topics) sum += t.count;
    EXPECT_EQ(sum, bag->messages);
  }
}

TEST(Rosbag2Samples, NoneHasALaserScanTopicAndResolvingSaysSo) {
  for (const fs::path& folder : bagFolders()) {
    SCOPED_TRACE(folder.string());
    try {
      loadRun(folder.string());
      ADD_FAILURE() << "loaded";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(folder.string() +
                                           ": no sensor_msgs/msg/LaserScan topic in the bag"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace apfm::bag
