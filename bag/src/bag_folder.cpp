#include "apfm/bag/bag_folder.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <unordered_map>
#include <unordered_set>

#include "apfm/bag/storage.h"
#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/quoted.h"
#include "apfm/reached_file.h"
#include "yaml_depth.h"

namespace apfm::bag {
namespace fs = std::filesystem;
namespace {

constexpr int kNewestMetadataVersion = 9;

struct Listing {
  std::vector<std::string> files;
  std::string storage;
  bool zstd_messages = false;
  int version = 0;
};

/// A file metadata.yaml lists, which must lie in the bag's folder: no absolute path, and nothing
/// that leaves the folder through `..` or a symbolic link.
std::string listedFile(const std::string& folder, const std::string& yaml_path,
                       const std::string& name) {
  const fs::path relative = fs::path(name).lexically_normal();
  const auto refuse = [&](const std::string& why) {
    throw Error(yaml_path + ": lists " + quotedExcerpt(name) + ", " + why +
                " (a bag's files are in its folder)");
  };
  if (name.empty()) refuse("an empty name");
  if (relative.is_absolute()) refuse("an absolute path");
  if (!relative.empty() && *relative.begin() == "..") refuse("a path out of the folder");
  const fs::path file = fs::path(folder) / relative;
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(file, ec);
  const fs::path home = fs::weakly_canonical(folder, ec);
  if (!ec) {
    const auto end = std::mismatch(home.begin(), home.end(), real.begin(), real.end()).first;
    if (end != home.end()) refuse("a link out of the folder");
  }
  return file.string();
}

Listing readMetadata(const std::string& folder, const std::string& yaml_path,
                     std::vector<std::string>& notes) {
  Listing out;
  YAML::Node root;
  // Read by us (only a regular file, bounded, without blocking), parsed from memory.
  const std::string text = readRegularFile(yaml_path, kMaxSmallFileBytes);
  const auto tooDeep = [&](std::size_t line) {
    return Error(yaml_path + ": line " + std::to_string(line) + ": nesting deeper than " +
                 std::to_string(kMaxYamlDepth) + " levels (a rosbag2 metadata.yaml has five)");
  };
  if (const std::size_t line = firstLineTooDeep(text, kMaxYamlDepth)) throw tooDeep(line);
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw tooDeep(static_cast<std::size_t>(e.mark.line + 1));  // what the scan above missed
  } catch (const YAML::Exception& e) {
    throw Error(yaml_path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  try {
    const YAML::Node info = root["rosbag2_bagfile_information"];
    if (!info || !info.IsMap()) {
      throw Error(yaml_path + ": no `rosbag2_bagfile_information` (not a rosbag2 metadata file)");
    }
    out.version = info["version"] ? info["version"].as<int>() : 0;
    if (out.version > kNewestMetadataVersion) {
      notes.push_back(yaml_path + ": metadata version " + std::to_string(out.version) +
                      " is newer than this program knows (" +
                      std::to_string(kNewestMetadataVersion) + "); reading what it can");
    }
    if (info["storage_identifier"]) out.storage = info["storage_identifier"].as<std::string>();
    const std::string format =
        info["compression_format"] ? info["compression_format"].as<std::string>() : "";
    const std::string mode =
        info["compression_mode"] ? info["compression_mode"].as<std::string>() : "";
    if (!format.empty() && format != "zstd") {
      throw Error(yaml_path + ": compression_format \"" + format + "\" is not supported (zstd is)");
    }
    // FILE mode needs nothing here: each file is told a zstd frame by its first bytes.
    out.zstd_messages = format == "zstd" && mode == "MESSAGE";
    const YAML::Node paths = info["relative_file_paths"];
    if (!paths || !paths.IsSequence()) {
      throw Error(yaml_path + ": no `relative_file_paths` list");
    }
    std::unordered_set<std::string> listed;
    for (const YAML::Node& p : paths) {
      const std::string name = p.as<std::string>();
      out.files.push_back(listedFile(folder, yaml_path, name));
      if (!listed.insert(out.files.back()).second) {
        throw Error(yaml_path + ": lists " + quotedExcerpt(name) + " twice");
      }
    }
  } catch (const YAML::Exception& e) {
    throw Error(yaml_path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return out;
}

}  // namespace

BagFolder::BagFolder(const std::string& folder) {
  const std::string yaml_path = (fs::path(folder) / "metadata.yaml").string();
  std::error_code ec;
  Listing listing;
  std::vector<std::string> notes;
  if (fs::exists(yaml_path, ec)) {
    listing = readMetadata(folder, yaml_path, notes);
    if (listing.files.empty()) throw Error(yaml_path + ": lists no storage files");
    for (const std::string& f : listing.files) {
      if (!fs::exists(f, ec)) {
        throw Error(yaml_path + ": lists " + fs::path(f).filename().string() +
                    ", which is missing from the folder");
      }
    }
  } else {
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".db3" || ext == ".mcap" || ext == ".zstd")) {
        listing.files.push_back(entry.path().string());
      }
    }
    std::sort(listing.files.begin(), listing.files.end());
    if (listing.files.empty()) {
      throw Error(folder + ": not a bag folder (no metadata.yaml, no .db3 or .mcap files)");
    }
  }
  version_ = listing.version;
  for (const std::string& f : listing.files) {
    files_.push_back(openStorageFile(f, listing.zstd_messages));
  }
  // One topic list over the files, in order of first appearance (found by hash: files may
  // hold tens of thousands of topics).
  std::unordered_map<std::string, std::size_t> topic_by_name;
  for (const auto& file : files_) {
    const BagInfo& fi = file->info();
    std::vector<std::size_t> map;
    for (const TopicInfo& t : fi.topics) {
      const auto [it, added] = topic_by_name.try_emplace(t.name, info_.topics.size());
      if (added) info_.topics.push_back(TopicInfo{t.name, t.type, 0});
      info_.topics[it->second].count += t.count;
      map.push_back(it->second);
    }
    topic_map_.push_back(std::move(map));
    if (fi.messages > 0) {
      if (info_.messages == 0 || fi.start_time_ns < info_.start_time_ns) {
        info_.start_time_ns = fi.start_time_ns;
      }
      if (info_.messages == 0 || fi.end_time_ns > info_.end_time_ns) {
        info_.end_time_ns = fi.end_time_ns;
      }
    }
    info_.messages += fi.messages;
    info_.files.insert(info_.files.end(), fi.files.begin(), fi.files.end());
    if (info_.storage.empty()) info_.storage = fi.storage;
    damage_.insert(damage_.end(), file->damage().begin(), file->damage().end());
  }
  damage_.insert(damage_.end(), notes.begin(), notes.end());
}

BagFolder::~BagFolder() = default;

void BagFolder::readMessages(const std::vector<bool>& wanted, const MessageFn& fn,
                             const ProgressFn& progress, const std::atomic<bool>* cancel) {
  std::uint64_t number_base = 0;
  // What damage_ holds, by hash: each file may add millions of places.
  std::unordered_set<std::string> known(damage_.begin(), damage_.end());
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const auto& map = topic_map_[i];
    std::vector<bool> file_wanted(map.size());
    for (std::size_t t = 0; t < map.size(); ++t) file_wanted[t] = wanted[map[t]];
    const double n = static_cast<double>(files_.size());
    const ProgressFn part = [&](double f) {
      if (progress) progress((static_cast<double>(i) + f) / n);
    };
    files_[i]->readMessages(
        file_wanted,
        [&](const BagMessage& m) {
          fn(BagMessage{map[m.topic], m.log_time_ns, number_base + m.number, m.data});
        },
        part, cancel);
    number_base += files_[i]->info().messages;
    for (const std::string& d : files_[i]->damage()) {
      if (known.insert(d).second) damage_.push_back(d);
    }
  }
}

}  // namespace apfm::bag
