#pragma once

#include <simdjson.h>

#include <string>

namespace apfm {

/// A file's bytes as simdjson wants them (followed by SIMDJSON_PADDING readable bytes), with as
/// little fresh memory as possible: the file is mapped from the page cache (prefaulted), since
/// on some machines first touching fresh pages costs more than parsing them; a file whose size
/// leaves too little slack in its last page is read into a padded copy instead.
class MappedJsonFile {
 public:
  /// False when the file cannot be opened or read (the caller reports why, its own way).
  bool open(const std::string& path);
  ~MappedJsonFile();

  /// The file's size in bytes.
  std::size_t size() const { return file_size_; }
  /// The bytes, a UTF-8 byte-order mark skipped.
  simdjson::padded_string_view json() const;

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t file_size_ = 0;
  void* map_ = nullptr;
  std::size_t map_size_ = 0;
  simdjson::padded_string copy_;
};

}  // namespace apfm
