#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "apfm/bag/bag_info.h"
#include "apfm/forces_file.h"

namespace apfm::bag {

/// One message as a storage hands it out. `data` is valid only during the callback (it points
/// into a decompressed chunk or a database row).
struct BagMessage {
  std::size_t topic = 0;         ///< index into BagInfo::topics
  std::int64_t log_time_ns = 0;  ///< when the recorder received it
  std::uint64_t number = 0;      ///< the message's place in the storage (1 first), for warnings
  std::span<const std::byte> data;
};
using MessageFn = std::function<void(const BagMessage&)>;

/// A storage that holds the messages of a bag: one MCAP, one sqlite3 file, or a bag folder of
/// them. Damage a storage can read past (a bad chunk, a truncated tail, an unreadable row) is
/// skipped and noted in damage(); damage that leaves nothing to read throws apfm::Error.
class MessageSource {
 public:
  virtual ~MessageSource() = default;
  /// Topics and counts, from the storage's index where it has one (no message is read).
  virtual const BagInfo& info() const = 0;
  /// Calls `fn` for each message whose topic `wanted` marks (indexes BagInfo::topics), in the
  /// storage's order. Reports progress in [0, 1]; throws apfm::Error "<file>: cancelled" when
  /// `cancel` becomes true.
  virtual void readMessages(const std::vector<bool>& wanted, const MessageFn& fn,
                            const ProgressFn& progress, const std::atomic<bool>* cancel) = 0;
  /// The places skipped as damaged, each "<file>: <where>: <what>" (byte offset or message
  /// number), in the order met.
  const std::vector<std::string>& damage() const { return damage_; }

 protected:
  std::vector<std::string> damage_;
};

/// The one warning line for a list of damaged places ("skipped N damaged parts: first, ...");
/// empty when there are none.
std::string damageWarning(const std::vector<std::string>& damage);

}  // namespace apfm::bag
