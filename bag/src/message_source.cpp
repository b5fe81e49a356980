#include "apfm/bag/message_source.h"

#include <algorithm>
#include <string_view>
#include <unordered_set>

namespace apfm::bag {

std::vector<std::uint64_t> MessageSource::readMessagesInParts(const std::vector<bool>& wanted,
                                                              const PartMessageFn& fn,
                                                              std::size_t /*parts*/,
                                                              const ProgressFn& progress,
                                                              const std::atomic<bool>* cancel) {
  // One part: its numbers are the storage's, so its count is never needed to renumber.
  std::uint64_t last = 0;
  readMessages(
      wanted,
      [&](const BagMessage& m) {
        last = m.number;
        fn(0, m);
      },
      progress, cancel);
  return {last};
}

std::string damageWarning(const std::vector<std::string>& damage) {
  // By hash: a bag of millions of undecodable messages has millions of places.
  std::vector<std::string_view> unique;
  std::unordered_set<std::string_view> seen;
  for (const std::string& d : damage) {
    if (seen.insert(d).second) unique.push_back(d);
  }
  if (unique.empty()) return {};
  if (unique.size() == 1) return "skipped damaged part: " + std::string(unique.front());
  // One line however much is damaged: the count, and the first few places.
  std::string line = "skipped " + std::to_string(unique.size()) + " damaged parts: ";
  const std::size_t shown = std::min<std::size_t>(unique.size(), 3);
  for (std::size_t i = 0; i < shown; ++i) {
    line += i ? "; " : "";
    line += unique[i];
  }
  if (shown < unique.size()) line += "; ...";
  return line;
}

}  // namespace apfm::bag
