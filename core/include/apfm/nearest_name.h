#pragma once

#include <optional>
#include <string>
#include <vector>

namespace apfm {

/// The name among `candidates` a mistyped `word` most likely meant, for "did you mean ...?"
/// hints in usage errors: the candidate with the smallest optimal-string-alignment distance
/// (insertions, deletions, substitutions and swaps of two neighbours each count 1), if that
/// distance is at most a third of the word's length (at least 1, at most 3); otherwise the one
/// candidate that `word` is the start of. Leading dashes are ignored when measuring, so
/// "--exprot" finds "--export". Ties go to the first candidate. nullopt when none is close.
std::optional<std::string> nearestName(const std::string& word,
                                       const std::vector<std::string>& candidates);

/// The optimal-string-alignment distance between `a` and `b` (see nearestName).
std::size_t editDistance(const std::string& a, const std::string& b);

}  // namespace apfm
