#include "yaml_depth.h"

#include <vector>

namespace apfm::bag {

std::size_t firstLineTooDeep(std::string_view text, int max_depth) {
  std::vector<std::size_t> indents;  // the open block collections' indentation
  int flow = 0;                      // open [ and { (they may span lines)
  std::size_t line_no = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    ++line_no;
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    std::size_t i = line.find_first_not_of(' ');
    if (i == std::string_view::npos || line[i] == '#' || line[i] == '\r') continue;
    if (flow == 0) {
      while (!indents.empty() && indents.back() >= i) indents.pop_back();
      indents.push_back(i);
    }
    // "- - - x" opens a sequence per dash on one line.
    int dashes = 0;
    while (i + 1 < line.size() && line[i] == '-' && line[i + 1] == ' ') {
      ++dashes;
      i = line.find_first_not_of(' ', i + 1);
      if (i == std::string_view::npos) break;
    }
    const int block = static_cast<int>(indents.size()) + dashes;
    if (block + flow > max_depth) return line_no;
    char quote = 0;
    for (; i < line.size(); ++i) {
      const char c = line[i];
      if (quote) {
        if (c == quote) quote = 0;
        continue;
      }
      if (c == '\'' || c == '"') {
        quote = c;
      } else if (c == '#' && (i == 0 || line[i - 1] == ' ')) {
        break;  // a comment to the end of the line
      } else if (c == '[' || c == '{') {
        if (block + ++flow > max_depth) return line_no;
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
    }
  }
  return 0;
}

}  // namespace apfm::bag
