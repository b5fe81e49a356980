#include "apfm/bag/message_source.h"

#include <algorithm>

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
  std::vector<std::string> unique;
  for (const std::string& d : damage) {
    if (std::find(unique.begin(), unique.end(), d) == unique.end()) unique.push_back(d);
  }
  if (unique.empty()) return {};
  if (unique.size() == 1) return "skipped damaged part: " + unique.front();
  // One line however much is damaged: the count, and the first few places.
  std::string line = "skipped " + std::to_string(unique.size()) + " damaged parts: ";
  const std::size_t shown = std::min<std::size_t>(unique.size(), 3);
  for (std::size_t i = 0; i < shown; ++i) line += (i ? "; " : "") + unique[i];
  if (shown < unique.size()) line += "; ...";
  return line;
}

}  // namespace apfm::bag
