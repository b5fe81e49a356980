#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

/// The MCAP container's fixed parts, shared by the reader and the writer
/// (https://mcap.dev/spec: magic, record opcodes, CRC-32).
namespace apfm::bag::mcap {

/// The 8 bytes that open and close every MCAP file: 0x89 "MCAP0" "\r\n".
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

/// Record opcodes of MCAP version 0. Opcodes 0x80-0xFF are private; others unknown are skipped.
enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// CRC-32 (the zlib / ISO-HDLC polynomial MCAP uses), continued from `crc` (0 to start).
std::uint32_t crc32(std::span<const std::byte> bytes, std::uint32_t crc = 0);
/// The same over the bytes of a string.
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);
/// The CRC-32 of A followed by B from the CRCs of each and B's length (zlib's crc32_combine):
/// chunks CRC'd on their own threads continue the file's CRC without being read again.
std::uint32_t crc32Combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t length_b);

// Writing MCAP's little-endian fields, strings and records onto a byte string.
void putU8(std::string& out, std::uint8_t v);
void putU16(std::string& out, std::uint16_t v);
void putU32(std::string& out, std::uint32_t v);
void putU64(std::string& out, std::uint64_t v);
/// `n` as a uint32 length; throws apfm::Error "<what> is longer than MCAP allows" past it.
std::uint32_t length32(std::size_t n, std::string_view what);
/// A uint32 length, then the bytes.
void putString(std::string& out, std::string_view s);
/// A record: opcode, uint64 length, content.
void appendRecord(std::string& out, Opcode opcode, std::string_view content);

}  // namespace apfm::bag::mcap
