#include "apfm/bag/storage.h"

#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "apfm/bag/bag_folder.h"
#include "apfm/bag/mcap_reader.h"
#include "apfm/bag/sqlite_bag_reader.h"
#include "apfm/error.h"
#include "file_bytes.h"
#include "mcap_format.h"

namespace apfm::bag {
namespace {

constexpr unsigned char kSqliteMagic[16] = {'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f',
                                            'o', 'r', 'm', 'a', 't', ' ', '3', 0};
constexpr unsigned char kZstdMagic[4] = {0x28, 0xB5, 0x2F, 0xFD};
// A whole bag file decompressed is believed up to kMaxCompressionRatio times its size, and up to
// these sizes: an MCAP is held in memory, a database goes to /tmp.
constexpr unsigned long long kMaxMcapInMemoryBytes = 512ull << 20;
constexpr unsigned long long kMaxDatabaseBytes = 16ull << 30;

// Decompresses a FILE-mode `.zstd` into memory (an MCAP is read there) or a temporary file
// (sqlite needs a file), frame by frame with bounded buffers.
// `out` gets the bytes and the total so far; it throws to stop.
void decompressFile(const std::string& path, unsigned long long max_bytes,
                    const std::function<void(const void*, std::size_t)>& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open");
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(path, ec);
  if (!ec)
    max_bytes =
        std::min<unsigned long long>(max_bytes, file_size * kMaxCompressionRatio + (1u << 20));
  ZSTD_DCtx* ctx = ZSTD_createDCtx();
  std::vector<char> ibuf(ZSTD_DStreamInSize()), obuf(ZSTD_DStreamOutSize());
  unsigned long long total = 0;
  std::size_t last = 0;
  try {
    while (in) {
      in.read(ibuf.data(), static_cast<std::streamsize>(ibuf.size()));
      const auto got = static_cast<std::size_t>(in.gcount());
      if (got == 0) break;
      ZSTD_inBuffer input{ibuf.data(), got, 0};
      while (input.pos < input.size) {
        ZSTD_outBuffer output{obuf.data(), obuf.size(), 0};
        last = ZSTD_decompressStream(ctx, &output, &input);
        if (ZSTD_isError(last)) {
          throw Error(path + ": does not decompress (zstd: " + ZSTD_getErrorName(last) + ")");
        }
        total += output.pos;
        if (total > max_bytes) {
          throw Error(path + ": decompresses to more than " + std::to_string(max_bytes >> 20) +
                      " MiB (at most " + std::to_string(kMaxCompressionRatio) +
                      " times its size, an MCAP 512 MiB, a database 16 GiB)");
        }
        out(obuf.data(), output.pos);
      }
    }
    if (last != 0) throw Error(path + ": the zstd file is truncated");
  } catch (...) {
    ZSTD_freeDCtx(ctx);
    throw;
  }
  ZSTD_freeDCtx(ctx);
}

// A sqlite reader on a decompressed copy that removes the copy when done.
class TempSqliteBag : public MessageSource {
 public:
  TempSqliteBag(const std::string& tmp, const std::string& name, bool zstd_messages)
      : tmp_(tmp), reader_(tmp, name, zstd_messages) {}
  ~TempSqliteBag() override { std::remove(tmp_.c_str()); }
  const BagInfo& info() const override { return reader_.info(); }
  void readMessages(const std::vector<bool>& wanted, const MessageFn& fn,
                    const ProgressFn& progress, const std::atomic<bool>* cancel) override {
    reader_.readMessages(wanted, fn, progress, cancel);
    damage_ = reader_.damage();
  }

 private:
  std::string tmp_;
  SqliteBagReader reader_;
};

std::unique_ptr<MessageSource> openCompressedFile(const std::string& path, bool zstd_messages) {
  // The first decompressed bytes tell MCAP (kept in memory) from sqlite (streamed to a
  // temporary file as it decompresses): no whole database is ever held in memory.
  std::vector<std::byte> bytes;
  std::string tmp;
  FILE* f = nullptr;
  enum class Kind { kUnknown, kMcap, kSqlite } kind = Kind::kUnknown;
  const auto fail = [&](const std::string& why) {
    if (f) std::fclose(f);
    f = nullptr;
    if (!tmp.empty()) std::remove(tmp.c_str());
    throw Error(why);
  };
  try {
    decompressFile(path, kMaxDatabaseBytes, [&](const void* p, std::size_t n) {
      const auto* b = static_cast<const std::byte*>(p);
      if (kind == Kind::kSqlite) {
        if (std::fwrite(b, 1, n, f) != n) fail(path + ": cannot write the decompressed database");
        return;
      }
      bytes.insert(bytes.end(), b, b + n);
      if (kind == Kind::kMcap) {
        if (bytes.size() > kMaxMcapInMemoryBytes) {
          fail(path +
               ": decompresses to an MCAP of more than 512 MiB (it is held in memory): "
               "decompress it with zstd -d and open that");
        }
        return;
      }
      if (bytes.size() < 16) return;
      if (std::memcmp(bytes.data(), mcap::kMagic, 8) == 0) {
        kind = Kind::kMcap;
      } else if (std::memcmp(bytes.data(), kSqliteMagic, 16) == 0) {
        kind = Kind::kSqlite;
        tmp = (std::filesystem::temp_directory_path() / "apfm_bag_XXXXXX").string();
        const int fd = ::mkstemp(tmp.data());
        if (fd < 0) {
          tmp.clear();
          fail(path + ": cannot create a temporary file to decompress into");
        }
        f = ::fdopen(fd, "wb");
        if (!f) {
          ::close(fd);
          fail(path + ": cannot write the decompressed database to " + tmp);
        }
        if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) {
          fail(path + ": cannot write the decompressed database to " + tmp);
        }
        bytes = {};
      } else {
        fail(path + ": decompresses to neither an MCAP file nor a sqlite3 database");
      }
    });
  } catch (...) {
    if (f) std::fclose(f);
    f = nullptr;
    if (!tmp.empty()) std::remove(tmp.c_str());
    throw;
  }
  if (kind == Kind::kUnknown && bytes.size() >= 8 &&
      std::memcmp(bytes.data(), mcap::kMagic, 8) == 0) {
    kind = Kind::kMcap;
  }
  if (kind == Kind::kMcap)
    return std::make_unique<McapReader>(path, FileBytes::own(std::move(bytes)));
  if (kind == Kind::kUnknown) {
    throw Error(path + ": decompresses to neither an MCAP file nor a sqlite3 database");
  }
  const bool closed = std::fclose(f) == 0;
  f = nullptr;
  if (!closed) fail(path + ": cannot write the decompressed database to " + tmp);
  try {
    return std::make_unique<TempSqliteBag>(tmp, path, zstd_messages);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

}  // namespace

Storage detectStorage(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Storage::kFolder;
  const std::vector<std::byte> head = readFileHead(path, 16);
  if (head.size() >= 8 && std::memcmp(head.data(), mcap::kMagic, 8) == 0) return Storage::kMcap;
  if (head.size() >= 16 && std::memcmp(head.data(), kSqliteMagic, 16) == 0) return Storage::kSqlite;
  if (head.size() >= 4 && std::memcmp(head.data(), kZstdMagic, 4) == 0) return Storage::kZstd;
  return Storage::kUnknown;
}

std::unique_ptr<MessageSource> openStorageFile(const std::string& path, bool zstd_messages) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_directory(status)) {
    throw Error(path +
                ": not a regular file (a FIFO, device or socket): a bag's storage file "
                "must be one");
  }
  switch (detectStorage(path)) {
    case Storage::kMcap:
      return std::make_unique<McapReader>(path);
    case Storage::kSqlite:
      return std::make_unique<SqliteBagReader>(path, path, zstd_messages);
    case Storage::kZstd:
      return openCompressedFile(path, zstd_messages);
    case Storage::kFolder:
      throw Error(path + ": is a folder, where a storage file was expected");
    case Storage::kUnknown:
      break;
  }
  if (!std::filesystem::exists(path, ec)) throw Error(path + ": no such file");
  if (std::filesystem::file_size(path, ec) == 0) throw Error(path + ": the file is empty");
  throw Error(path + ": not a bag (neither MCAP nor sqlite3 nor zstd by its first bytes)");
}

std::unique_ptr<MessageSource> openBag(const std::string& path) {
  if (detectStorage(path) == Storage::kFolder) return std::make_unique<BagFolder>(path);
  // metadata.yaml itself stands for its folder.
  if (std::filesystem::path(path).filename() == "metadata.yaml") {
    return std::make_unique<BagFolder>(std::filesystem::path(path).parent_path().string());
  }
  return openStorageFile(path, false);
}

}  // namespace apfm::bag
