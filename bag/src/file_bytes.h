#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace apfm::bag {

/// A whole file's bytes, mapped read-only (so that a big bag costs address space, not memory,
/// and only the chunks read are paged in), or held in memory when decompressed.
class FileBytes {
 public:
  /// Maps `path`; throws apfm::Error "<path>: cannot open: <reason>".
  static FileBytes map(const std::string& path);
  static FileBytes own(std::vector<std::byte> bytes);

  FileBytes() = default;
  FileBytes(FileBytes&& other) noexcept;
  FileBytes& operator=(FileBytes&& other) noexcept;
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  ~FileBytes();

  std::span<const std::byte> bytes() const { return {data_, size_}; }
  /// Tells the kernel the mapped pages under `part` (a span of bytes()) are not needed for now:
  /// they leave the process's resident memory and are read from the file again if touched.
  /// A bag read chunk by chunk would otherwise end with the whole file resident. Does nothing
  /// for bytes held in memory.
  void release(std::span<const std::byte> part) const;

 private:
  const std::byte* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
  std::vector<std::byte> owned_;
};

/// The first `n` bytes of a regular file (fewer when it is shorter); empty when it cannot be
/// read or is no regular file (opened without blocking: a FIFO is not waited on).
std::vector<std::byte> readFileHead(const std::string& path, std::size_t n);

}  // namespace apfm::bag
