#include "apfm/bag/mcap_chunk.h"

#include <zstd.h>

#include <algorithm>
#include <cstring>

#include "apfm/error.h"
#include "mcap_format.h"

namespace apfm::bag {
namespace {

// The opcodes and record helpers of mcap_format.h.
using namespace mcap;

constexpr std::string_view kCompression = "zstd";
// The chunk record up to its compressed records: opcode and length, then message start and end
// time, uncompressed size, uncompressed CRC, the compression's name, the records' length.
constexpr std::size_t kChunkHead = 1 + 8 + 8 + 8 + 8 + 4 + (4 + kCompression.size()) + 8;

// A little-endian field written over bytes already there.
template <typename T>
void setLe(std::string& out, std::size_t at, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out[at + i] = static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xFF);
  }
}

}  // namespace

void McapChunk::FreeContext::operator()(ZSTD_CCtx_s* ctx) const { ZSTD_freeCCtx(ctx); }

McapChunk::McapChunk(int zstd_level) : level_(zstd_level) {}
McapChunk::~McapChunk() = default;
McapChunk::McapChunk(McapChunk&&) noexcept = default;
McapChunk& McapChunk::operator=(McapChunk&&) noexcept = default;

void McapChunk::addMessage(std::uint16_t channel_id, std::uint32_t sequence,
                           std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                           std::string_view data) {
  if (records_.empty()) start_time_ = end_time_ = log_time_ns;
  start_time_ = std::min(start_time_, log_time_ns);
  end_time_ = std::max(end_time_, log_time_ns);
  index_[channel_id].emplace_back(log_time_ns, records_.size());
  putU8(records_, static_cast<std::uint8_t>(Opcode::kMessage));
  putU64(records_, 2 + 4 + 8 + 8 + data.size());
  putU16(records_, channel_id);
  putU32(records_, sequence);
  putU64(records_, log_time_ns);
  putU64(records_, publish_time_ns);
  records_.append(data);
}

void McapChunk::seal(Sealed& out) {
  struct Emptied {
    McapChunk& chunk;
    ~Emptied() {
      chunk.records_.clear();
      // The channels stay (with their vectors' capacity): the next chunk has the same ones.
      for (auto& [channel, entries] : chunk.index_) entries.clear();
    }
  } emptied{*this};
  if (!ctx_) {
    ctx_.reset(ZSTD_createCCtx());
    if (!ctx_) throw Error("zstd compression failed: no compression context");
  }
  ZSTD_CCtx_reset(ctx_.get(), ZSTD_reset_session_and_parameters);
  ZSTD_CCtx_setParameter(ctx_.get(), ZSTD_c_compressionLevel, level_);

  // The records are compressed straight into their place in the chunk record.
  out.bytes.resize(kChunkHead + ZSTD_compressBound(records_.size()));
  const std::size_t n =
      ZSTD_compress2(ctx_.get(), out.bytes.data() + kChunkHead, out.bytes.size() - kChunkHead,
                     records_.data(), records_.size());
  if (ZSTD_isError(n)) {
    throw Error(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  }
  out.bytes.resize(kChunkHead + n);
  std::size_t at = 0;
  setLe<std::uint8_t>(out.bytes, at, static_cast<std::uint8_t>(Opcode::kChunk));
  setLe<std::uint64_t>(out.bytes, at += 1, out.bytes.size() - 9);
  setLe<std::uint64_t>(out.bytes, at += 8, start_time_);
  setLe<std::uint64_t>(out.bytes, at += 8, end_time_);
  setLe<std::uint64_t>(out.bytes, at += 8, records_.size());
  setLe<std::uint32_t>(out.bytes, at += 8, mcap::crc32(records_));
  setLe<std::uint32_t>(out.bytes, at += 4, static_cast<std::uint32_t>(kCompression.size()));
  std::memcpy(out.bytes.data() + (at += 4), kCompression.data(), kCompression.size());
  setLe<std::uint64_t>(out.bytes, at += kCompression.size(), n);

  out.record_length = out.bytes.size();
  out.start_time = start_time_;
  out.end_time = end_time_;
  out.uncompressed_size = records_.size();
  out.compressed_size = n;
  out.index_offsets.clear();
  out.counts.clear();
  std::string body;
  for (const auto& [channel, entries] : index_) {
    if (entries.empty()) continue;
    out.index_offsets.emplace_back(channel, out.bytes.size());
    out.counts.emplace_back(channel, entries.size());
    body.clear();
    putU16(body, channel);
    putU32(body, length32(entries.size() * 16, "a message index"));
    for (const auto& [time, offset] : entries) {
      putU64(body, time);
      putU64(body, offset);
    }
    appendRecord(out.bytes, Opcode::kMessageIndex, body);
  }
  out.crc = mcap::crc32(out.bytes);
}

}  // namespace apfm::bag
