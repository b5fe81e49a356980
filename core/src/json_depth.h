#pragma once

#include <cstddef>
#include <string_view>

namespace apfm {

/// Deeper documents are refused before parsing: nothing we read nests more than a few levels,
/// and a recursive walk of a document nested 100,000 deep would overflow the stack.
inline constexpr int kMaxJsonDepth = 256;

/// The offset of the first `[` or `{` of `text` (JSON) that opens level `max_depth + 1`, strings
/// skipped; npos when nothing nests that deep.
std::size_t firstTooDeep(std::string_view text, int max_depth);

}  // namespace apfm
