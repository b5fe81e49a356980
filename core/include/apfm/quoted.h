#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace apfm {

/// How many bytes of a quoted excerpt an error message shows: a 200 MB number must not make a
/// 200 MB error line.
inline constexpr std::size_t kMaxQuotedBytes = 60;

/// `text` made safe for one terminal line: control bytes (NUL, newline, ESC, DEL, ...) and the
/// backslash written as JSON escapes (\n, \u0000, \u001b), cut after kMaxQuotedBytes with
/// "... (N bytes)". A key holding "\u0000" no longer cuts the message, nor does an ANSI escape
/// reach the terminal.
std::string escapedExcerpt(std::string_view text, std::size_t max_bytes = kMaxQuotedBytes);

/// escapedExcerpt in single quotes: how messages quote a key, a cell or a token.
std::string quotedExcerpt(std::string_view text, std::size_t max_bytes = kMaxQuotedBytes);

}  // namespace apfm
