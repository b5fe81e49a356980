#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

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

/// How long an error line may be: a list in it is cut, and a longer line ends "... (N more
/// characters)".
inline constexpr std::size_t kMaxErrorLineBytes = 300;

/// `items` joined with ", ", cut after about `max_bytes` with "... and N more".
std::string joinedList(const std::vector<std::string>& items,
                       std::size_t max_bytes = kMaxErrorLineBytes / 2);

/// `line` whole when at most kMaxErrorLineBytes long, else its start and "... (N more
/// characters)": the last guard of every error line the programs print.
std::string cutLine(std::string_view line, std::size_t max_bytes = kMaxErrorLineBytes);

}  // namespace apfm
