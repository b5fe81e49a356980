#include "apfm/eval/npy_array.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

#include "apfm/error.h"
#include "apfm/json_file.h"

namespace apfm::eval {

namespace {

/// The value of `key` in the header's Python dict literal ("{'descr': '<i8', ...}"): the text
/// after "'key':" up to the next top-level comma or the closing brace, trimmed.
std::string dictValue(std::string_view header, std::string_view key, const std::string& where) {
  const std::string quoted = "'" + std::string(key) + "'";
  const std::size_t at = header.find(quoted);
  if (at == std::string_view::npos) throw Error(where + ": the header has no " + quoted);
  std::size_t i = header.find(':', at + quoted.size());
  if (i == std::string_view::npos)
    throw Error(where + ": the header's " + quoted + " has no value");
  ++i;
  int depth = 0;
  std::size_t end = i;
  for (; end < header.size(); ++end) {
    const char c = header[end];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth == 0 && (c == ',' || c == '}')) break;
  }
  std::string value(header.substr(i, end - i));
  const auto first = value.find_first_not_of(" \t");
  const auto last = value.find_last_not_of(" \t");
  return first == std::string::npos ? std::string() : value.substr(first, last - first + 1);
}

template <typename T>
T load(const char* p, bool swap) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

}  // namespace

NpyArray NpyArray::readFile(const std::string& path) { return parse(readTextFile(path), path); }

NpyArray NpyArray::parse(std::string_view bytes, const std::string& source) {
  static constexpr std::string_view kMagic("\x93NUMPY", 6);
  if (bytes.size() < 10 || bytes.substr(0, 6) != kMagic) {
    throw Error(source + ": not a NumPy .npy file (no \\x93NUMPY magic)");
  }
  const auto major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_length = 0;
  std::size_t offset = 0;
  if (major == 1) {
    header_length = static_cast<unsigned char>(bytes[8]) |
                    static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8;
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw Error(source + ": the .npy header is cut short");
    for (int i = 3; i >= 0; --i) {
      header_length = header_length << 8 | static_cast<unsigned char>(bytes[8 + i]);
    }
    offset = 12;
  } else {
    throw Error(source + ": .npy format version " + std::to_string(major) +
                " (this reader knows 1 to 3)");
  }
  if (header_length > bytes.size() - offset) throw Error(source + ": the .npy header is cut short");
  const std::string_view header = bytes.substr(offset, header_length);
  const std::string where = source + ": header";

  std::string descr = dictValue(header, "descr", where);
  if (descr.size() < 5 || descr.front() != '\'' || descr.back() != '\'') {
    throw Error(where + ": 'descr' is " + descr + ", not a plain type such as '<i8'");
  }
  descr = descr.substr(1, descr.size() - 2);
  const char order = descr[0];
  const char kind = descr[1];
  const std::string size_text = descr.substr(2);
  if ((order != '<' && order != '>' && order != '|' && order != '=') ||
      (kind != 'i' && kind != 'u' && kind != 'f') ||
      (size_text != "1" && size_text != "2" && size_text != "4" && size_text != "8") ||
      (kind == 'f' && size_text != "4" && size_text != "8")) {
    throw Error(where + ": type '" + descr + "' is not an integer or float this reader knows");
  }
  const std::size_t item = static_cast<std::size_t>(std::stoi(size_text));
  const bool little = std::endian::native == std::endian::little;
  const bool swap = item > 1 && ((order == '<' && !little) || (order == '>' && little));

  if (dictValue(header, "fortran_order", where) != "False") {
    throw Error(where + ": Fortran order (column-major) is not read; save with C order");
  }
  const std::string shape_text = dictValue(header, "shape", where);
  if (shape_text.size() < 2 || shape_text.front() != '(' || shape_text.back() != ')') {
    throw Error(where + ": 'shape' is " + shape_text + ", not a tuple");
  }
  NpyArray out;
  std::size_t count = 1;
  std::size_t i = 1;
  while (i < shape_text.size() - 1) {
    while (i < shape_text.size() - 1 && (shape_text[i] == ' ' || shape_text[i] == ',')) ++i;
    if (i >= shape_text.size() - 1) break;
    std::size_t end = i;
    while (end < shape_text.size() - 1 && shape_text[end] >= '0' && shape_text[end] <= '9') ++end;
    if (end == i || end - i > 12) throw Error(where + ": 'shape' " + shape_text + " is not sizes");
    const std::size_t n = std::stoull(shape_text.substr(i, end - i));
    out.shape_.push_back(n);
    if (n != 0 && count > std::numeric_limits<std::size_t>::max() / n) {
      throw Error(where + ": 'shape' " + shape_text + " is too large");
    }
    count *= n;
    i = end;
  }
  const std::size_t data = offset + header_length;
  if (count > (bytes.size() - data) / item) {
    throw Error(source + ": " + std::to_string(count) + " values of " + std::to_string(item) +
                " bytes announced, " + std::to_string(bytes.size() - data) + " bytes there");
  }
  out.values_.reserve(count);
  const char* p = bytes.data() + data;
  for (std::size_t k = 0; k < count; ++k, p += item) {
    double v = 0.0;
    if (kind == 'f') {
      v = item == 4 ? static_cast<double>(load<float>(p, swap)) : load<double>(p, swap);
    } else if (kind == 'i') {
      v = item == 1   ? static_cast<double>(load<std::int8_t>(p, swap))
          : item == 2 ? static_cast<double>(load<std::int16_t>(p, swap))
          : item == 4 ? static_cast<double>(load<std::int32_t>(p, swap))
                      : static_cast<double>(load<std::int64_t>(p, swap));
    } else {
      v = item == 1   ? static_cast<double>(load<std::uint8_t>(p, swap))
          : item == 2 ? static_cast<double>(load<std::uint16_t>(p, swap))
          : item == 4 ? static_cast<double>(load<std::uint32_t>(p, swap))
                      : static_cast<double>(load<std::uint64_t>(p, swap));
    }
    out.values_.push_back(v);
  }
  return out;
}

}  // namespace apfm::eval
