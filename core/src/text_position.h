#pragma once

#include <cstddef>
#include <string>

namespace apfm {

/// "line L, column C" (both from 1) of byte `offset` in `text`; columns count bytes.
std::string textPosition(const std::string& text, std::size_t offset);

}  // namespace apfm
