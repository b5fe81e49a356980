#pragma once

#include <cstddef>
#include <string_view>

namespace apfm::bag {

/// Deeper YAML documents are refused before parsing: a rosbag2 metadata.yaml nests five levels,
/// and yaml-cpp's own guard stops a deep one with nothing but "bad file".
inline constexpr int kMaxYamlDepth = 256;

/// The 1-based line of `text` (YAML) where the nesting of block collections (indentation and
/// `- ` entries) and flow collections (`[`, `{`; quoted scalars and comments skipped) together
/// first passes `max_depth` levels; 0 when nothing nests that deep.
std::size_t firstLineTooDeep(std::string_view text, int max_depth);

}  // namespace apfm::bag
