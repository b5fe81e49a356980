#pragma once

#include <memory>
#include <string>
#include <vector>

#include "apfm/bag/message_source.h"

namespace apfm::bag {

/// A rosbag2 bag folder played as one timeline: its `metadata.yaml` (versions 4 to 9; either
/// form of `offered_qos_profiles`, which is not needed and not read) names the storage files and
/// the compression (`zstd` in mode FILE or MESSAGE), and every listed file is read in turn. A
/// folder without metadata.yaml plays its `.db3` and `.mcap` files in name order. Topics of the
/// same name in several files are one topic.
class BagFolder : public MessageSource {
 public:
  /// Throws apfm::Error "<folder>/metadata.yaml: ..." on a bad metadata file, or naming the
  /// listed file that is missing or unreadable.
  explicit BagFolder(const std::string& folder);
  ~BagFolder() override;

  const BagInfo& info() const override { return info_; }
  void readMessages(const std::vector<bool>& wanted, const MessageFn& fn,
                    const ProgressFn& progress, const std::atomic<bool>* cancel) override;
  /// metadata.yaml's version (0 without one).
  int metadataVersion() const { return version_; }

 private:
  std::vector<std::unique_ptr<MessageSource>> files_;
  std::vector<std::vector<std::size_t>> topic_map_;  // per file: its topic -> our topic
  BagInfo info_;
  int version_ = 0;
};

}  // namespace apfm::bag
