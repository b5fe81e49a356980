#include "apfm/nearest_name.h"

#include <algorithm>

namespace apfm {
namespace {

std::string withoutDashes(const std::string& s) {
  const std::size_t start = s.find_first_not_of('-');
  return start == std::string::npos ? std::string() : s.substr(start);
}

}  // namespace

std::size_t editDistance(const std::string& a, const std::string& b) {
  // Three rows of the dynamic programme: a swap of neighbours looks two rows back.
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::optional<std::string> nearestName(const std::string& word,
                                       const std::vector<std::string>& candidates) {
  const std::string bare = withoutDashes(word);
  if (bare.empty()) return std::nullopt;
  const std::size_t limit = std::clamp<std::size_t>(bare.size() / 3, 1, 3);
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t d = editDistance(bare, withoutDashes(candidate));
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  if (best) return best;
  std::optional<std::string> prefixed;
  for (const std::string& candidate : candidates) {
    if (withoutDashes(candidate).rfind(bare, 0) != 0) continue;
    if (prefixed) return std::nullopt;  // more than one: no guess
    prefixed = candidate;
  }
  return prefixed;
}

}  // namespace apfm
