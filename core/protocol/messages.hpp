#pragma once
// Wire formats of the discovery / descriptor protocol (PROTOCOL.md is the byte-exact specification).
// Every multi-byte field is big-endian (network order, as TinyOS nx_uint16_t/nx_uint32_t are), so a
// frame captured on a real TMote Sky decodes with the same code. Payload bytes are untrusted: decode()
// never reads out of bounds and reports why it rejected a payload.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/common/utf8.hpp"

namespace smartobj::core::protocol {

// TinyOS Active Message types of the protocol.
inline constexpr std::uint8_t kAmHello = 0x50;
inline constexpr std::uint8_t kAmHelloReply = 0x51;
inline constexpr std::uint8_t kAmSleep = 0x52;
inline constexpr std::uint8_t kAmDescriptorRequest = 0x53;
// Descriptor fragments use AM types 0xC0..0xFF: 0b11SSSCCC, SSS = sequence number (SN, 0..7) and
// CCC = fragment count - 1. The SN and count thus ride in the TinyOS header's AM type byte, which leaves the
// whole 28-byte payload to the paper's layout: 2-byte SID, then 26 data bytes.
inline constexpr std::uint8_t kAmFragmentMask = 0xC0;

inline constexpr std::size_t kDefaultPayloadBytes = 28;  // TinyOS TOSH_DATA_LENGTH
inline constexpr std::size_t kSidBytes = 2;
inline constexpr std::size_t kMaxFragmentsPerBlock = 7;
inline constexpr std::size_t kDefaultFragmentDataBytes = kDefaultPayloadBytes - kSidBytes;  // 26
inline constexpr std::size_t kMaxBlockBytes = kMaxFragmentsPerBlock * kDefaultFragmentDataBytes;  // 182
inline constexpr std::size_t kMaxNameBytes = 16;

// The name a mote replies with: its object's name cut to kMaxNameBytes at a character boundary.
inline std::string hello_name(std::string_view object_name) { return common::utf8_prefix(object_name, kMaxNameBytes); }

struct Hello {
  std::uint16_t sequence = 0;
  std::uint16_t reply_window_ms = 0;  // motes answer after a uniform jitter in [0, window)
  friend bool operator==(const Hello&, const Hello&) = default;
};

struct HelloReply {
  std::uint16_t mote_id = 0;
  std::uint16_t hello_sequence = 0;  // echo of the HELLO answered
  std::uint16_t block_count = 0;     // descriptor blocks the mote holds, SIDs 0..block_count-1
  std::string name;                  // object name or class, at most kMaxNameBytes bytes
  friend bool operator==(const HelloReply&, const HelloReply&) = default;
};

struct Sleep {
  std::uint32_t duration_ms = 0;
  friend bool operator==(const Sleep&, const Sleep&) = default;
};

// Either every block, or the blocks whose bit is set in `bitmap`: bit i (LSB first within a byte) of the
// bitmap names SID first_sid + i, for i < count.
struct DescriptorRequest {
  bool all = true;
  std::uint16_t first_sid = 0;
  std::uint16_t count = 0;
  std::vector<std::uint8_t> bitmap;
  bool wants(std::uint16_t sid) const;
  friend bool operator==(const DescriptorRequest&, const DescriptorRequest&) = default;
};
// How many SIDs one request can cover in a payload of `payload_bytes`.
std::size_t max_request_sids(std::size_t payload_bytes = kDefaultPayloadBytes);

struct DescriptorFragment {
  std::uint16_t sid = 0;
  std::uint8_t sn = 0;     // 0..count-1
  std::uint8_t count = 1;  // 1..7
  std::vector<std::uint8_t> data;
  friend bool operator==(const DescriptorFragment&, const DescriptorFragment&) = default;
};

using Message = std::variant<Hello, HelloReply, Sleep, DescriptorRequest, DescriptorFragment>;

struct Encoded {
  std::uint8_t am_type = 0;
  std::vector<std::uint8_t> payload;
};

Encoded encode(const Hello& m);
Encoded encode(const HelloReply& m);  // name longer than kMaxNameBytes: std::invalid_argument
Encoded encode(const Sleep& m);
Encoded encode(const DescriptorRequest& m);  // bitmap size must be ceil(count/8)
Encoded encode(const DescriptorFragment& m);
Encoded encode(const Message& m);

bool is_fragment_am_type(std::uint8_t am_type);

enum class DecodeError {
  kNone,
  kUnknownAmType,
  kTooShort,
  kTooLong,       // longer than the configured payload or than the message can be
  kBadField,      // a field out of its range (SN >= count, name length, request mode, empty range ...)
  kLengthMismatch // a length field disagrees with the bytes present
};
std::string_view to_string(DecodeError e);

struct DecodeResult {
  std::optional<Message> message;
  DecodeError error = DecodeError::kNone;
};

// Parses one received payload; never throws, never reads past payload.
DecodeResult decode(std::uint8_t am_type, std::span<const std::uint8_t> payload,
                    std::size_t max_payload_bytes = kDefaultPayloadBytes);

}  // namespace smartobj::core::protocol
