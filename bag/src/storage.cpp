#include "apfm/bag/storage.h"

#include <zstd.h>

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
// A whole bag file decompressed into memory or /tmp is believed up to this size.
constexpr unsigned long long kMaxDecompressedBytes = 16ull << 30;

// Decompresses a FILE-mode `.zstd` into memory (an MCAP is read there) or a temporary file
// (sqlite needs a file), frame by frame with bounded buffers.
void decompressFile(const std::string& path,
                    const std::function<void(const void*, std::size_t)>& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open");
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
        if (total > kMaxDecompressedBytes) throw Error(path + ": decompresses to more than 16 GB");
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
  // Peek at the first decompressed bytes to tell MCAP from sqlite.
  std::vector<std::byte> bytes;
  decompressFile(path, [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    bytes.insert(bytes.end(), b, b + n);
  });
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), mcap::kMagic, 8) == 0) {
    return std::make_unique<McapReader>(path, FileBytes::own(std::move(bytes)));
  }
  if (bytes.size() < 16 || std::memcmp(bytes.data(), kSqliteMagic, 16) != 0) {
    throw Error(path + ": decompresses to neither an MCAP file nor a sqlite3 database");
  }
  std::string tmp = (std::filesystem::temp_directory_path() / "apfm_bag_XXXXXX").string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw Error(path + ": cannot create a temporary file to decompress into");
  FILE* f = ::fdopen(fd, "wb");
  const bool ok = f && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (f) std::fclose(f);
  bytes = {};
  if (!ok) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot write the decompressed database to " + tmp);
  }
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
  std::error_code ec;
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
