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

/// What a bag's bytes are believed to hold before anything is allocated for them: a chunk or a
/// message decompresses to at most kMaxDecompressedBytes and to at most kMaxCompressionRatio
/// times its compressed size (plus 1 MiB); sqlite hands out no value longer than it either.
/// Beyond it the chunk or message is damage, skipped with a warning.
inline constexpr std::uint64_t kMaxDecompressedBytes = std::uint64_t{256} << 20;
inline constexpr std::uint64_t kMaxCompressionRatio = 4096;
/// Whether `claimed` decompressed bytes from `compressed` bytes are within the bounds above.
inline bool believableSize(std::uint64_t claimed, std::uint64_t compressed) {
  return claimed <= kMaxDecompressedBytes &&
         claimed <= compressed * kMaxCompressionRatio + (1u << 20);
}

/// One message as a storage hands it out. `data` is valid only during the callback (it points
/// into a decompressed chunk or a database row).
struct BagMessage {
  std::size_t topic = 0;         ///< index into BagInfo::topics
  std::int64_t log_time_ns = 0;  ///< when the recorder received it
  std::uint64_t number = 0;      ///< the message's place in the storage (1 first), for warnings
  std::span<const std::byte> data;
};
using MessageFn = std::function<void(const BagMessage&)>;
/// A message of one part of a storage read in parts (readMessagesInParts), with its part.
using PartMessageFn = std::function<void(std::size_t part, const BagMessage&)>;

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
  /// readMessages with the storage cut into at most `parts` parts read at once, part 0 on the
  /// calling thread and each other on a thread of its own: `fn(part, message)` is called on the
  /// part's thread with its messages in storage order, and every message of part p comes before
  /// those of part p + 1 in storage order. A message's `number` counts from its part's start;
  /// the result holds each part's count of messages (of every topic), by which a caller numbers
  /// them across parts. Progress is reported on the calling thread; the first failure (or
  /// cancel) stops every part and is rethrown here; damage() lists what every part skipped, in
  /// storage order. The default, for storages that cannot be cut, is one part: readMessages.
  virtual std::vector<std::uint64_t> readMessagesInParts(const std::vector<bool>& wanted,
                                                         const PartMessageFn& fn, std::size_t parts,
                                                         const ProgressFn& progress,
                                                         const std::atomic<bool>* cancel);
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
