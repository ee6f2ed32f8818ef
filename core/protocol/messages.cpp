#include "core/protocol/messages.hpp"

#include <stdexcept>

namespace smartobj::core::protocol {

namespace {

void put_u16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
}
void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put_u16(out, static_cast<std::uint16_t>(v >> 16));
  put_u16(out, static_cast<std::uint16_t>(v & 0xFFFF));
}
std::uint16_t get_u16(std::span<const std::uint8_t> p, std::size_t at) {
  return static_cast<std::uint16_t>((p[at] << 8) | p[at + 1]);
}
std::uint32_t get_u32(std::span<const std::uint8_t> p, std::size_t at) {
  return (static_cast<std::uint32_t>(get_u16(p, at)) << 16) | get_u16(p, at + 2);
}

constexpr std::size_t kHelloBytes = 4;
constexpr std::size_t kHelloReplyFixedBytes = 7;
constexpr std::size_t kSleepBytes = 4;
constexpr std::size_t kRequestRangeHeaderBytes = 5;
constexpr std::uint8_t kRequestAll = 0;
constexpr std::uint8_t kRequestBitmap = 1;

DecodeResult fail(DecodeError e) { return {std::nullopt, e}; }

DecodeResult decode_fixed_size(std::size_t expected, std::span<const std::uint8_t> p) {
  if (p.size() < expected) return fail(DecodeError::kTooShort);
  return fail(DecodeError::kTooLong);
}

}  // namespace

bool DescriptorRequest::wants(std::uint16_t sid) const {
  if (all) return true;
  if (sid < first_sid) return false;
  const std::size_t i = sid - first_sid;
  if (i >= count || i / 8 >= bitmap.size()) return false;
  return (bitmap[i / 8] >> (i % 8)) & 1U;
}

std::size_t max_request_sids(std::size_t payload_bytes) {
  return payload_bytes <= kRequestRangeHeaderBytes ? 0 : (payload_bytes - kRequestRangeHeaderBytes) * 8;
}

bool is_fragment_am_type(std::uint8_t am_type) { return (am_type & kAmFragmentMask) == kAmFragmentMask; }

Encoded encode(const Hello& m) {
  Encoded e{kAmHello, {}};
  put_u16(e.payload, m.sequence);
  put_u16(e.payload, m.reply_window_ms);
  return e;
}

Encoded encode(const HelloReply& m) {
  if (m.name.size() > kMaxNameBytes)
    throw std::invalid_argument("HelloReply: name '" + m.name + "' is longer than " + std::to_string(kMaxNameBytes) +
                                " bytes");
  Encoded e{kAmHelloReply, {}};
  put_u16(e.payload, m.mote_id);
  put_u16(e.payload, m.hello_sequence);
  put_u16(e.payload, m.block_count);
  e.payload.push_back(static_cast<std::uint8_t>(m.name.size()));
  e.payload.insert(e.payload.end(), m.name.begin(), m.name.end());
  return e;
}

Encoded encode(const Sleep& m) {
  Encoded e{kAmSleep, {}};
  put_u32(e.payload, m.duration_ms);
  return e;
}

Encoded encode(const DescriptorRequest& m) {
  Encoded e{kAmDescriptorRequest, {}};
  if (m.all) {
    e.payload.push_back(kRequestAll);
    return e;
  }
  if (m.count == 0 || m.bitmap.size() != (m.count + 7U) / 8U)
    throw std::invalid_argument("DescriptorRequest: bitmap of " + std::to_string(m.bitmap.size()) +
                                " bytes does not match a count of " + std::to_string(m.count) + " SIDs");
  e.payload.push_back(kRequestBitmap);
  put_u16(e.payload, m.first_sid);
  put_u16(e.payload, m.count);
  e.payload.insert(e.payload.end(), m.bitmap.begin(), m.bitmap.end());
  return e;
}

Encoded encode(const DescriptorFragment& m) {
  if (m.count < 1 || m.count > kMaxFragmentsPerBlock || m.sn >= m.count)
    throw std::invalid_argument("DescriptorFragment: SN " + std::to_string(m.sn) + " of " + std::to_string(m.count) +
                                " fragments is out of range");
  if (m.data.empty()) throw std::invalid_argument("DescriptorFragment: no data bytes");
  Encoded e{static_cast<std::uint8_t>(kAmFragmentMask | (m.sn << 3) | (m.count - 1)), {}};
  put_u16(e.payload, m.sid);
  e.payload.insert(e.payload.end(), m.data.begin(), m.data.end());
  return e;
}

Encoded encode(const Message& m) {
  return std::visit([](const auto& x) { return encode(x); }, m);
}

std::string_view to_string(DecodeError e) {
  switch (e) {
    case DecodeError::kNone: return "none";
    case DecodeError::kUnknownAmType: return "unknown_am_type";
    case DecodeError::kTooShort: return "too_short";
    case DecodeError::kTooLong: return "too_long";
    case DecodeError::kBadField: return "bad_field";
    case DecodeError::kLengthMismatch: return "length_mismatch";
  }
  return "?";
}

DecodeResult decode(std::uint8_t am_type, std::span<const std::uint8_t> p, std::size_t max_payload_bytes) {
  if (p.size() > max_payload_bytes) return fail(DecodeError::kTooLong);
  if (is_fragment_am_type(am_type)) {
    DescriptorFragment f;
    f.sn = static_cast<std::uint8_t>((am_type >> 3) & 0x7);
    f.count = static_cast<std::uint8_t>((am_type & 0x7) + 1);
    if (p.size() < kSidBytes + 1) return fail(DecodeError::kTooShort);
    if (f.count > kMaxFragmentsPerBlock || f.sn >= f.count) return fail(DecodeError::kBadField);
    f.sid = get_u16(p, 0);
    f.data.assign(p.begin() + kSidBytes, p.end());
    return {Message{std::move(f)}, DecodeError::kNone};
  }
  switch (am_type) {
    case kAmHello:
      if (p.size() != kHelloBytes) return decode_fixed_size(kHelloBytes, p);
      return {Message{Hello{get_u16(p, 0), get_u16(p, 2)}}, DecodeError::kNone};
    case kAmHelloReply: {
      if (p.size() < kHelloReplyFixedBytes) return fail(DecodeError::kTooShort);
      const std::size_t name_len = p[6];
      if (name_len > kMaxNameBytes) return fail(DecodeError::kBadField);
      if (p.size() != kHelloReplyFixedBytes + name_len) return fail(DecodeError::kLengthMismatch);
      HelloReply r{get_u16(p, 0), get_u16(p, 2), get_u16(p, 4),
                   std::string(p.begin() + kHelloReplyFixedBytes, p.end())};
      return {Message{std::move(r)}, DecodeError::kNone};
    }
    case kAmSleep:
      if (p.size() != kSleepBytes) return decode_fixed_size(kSleepBytes, p);
      return {Message{Sleep{get_u32(p, 0)}}, DecodeError::kNone};
    case kAmDescriptorRequest: {
      if (p.empty()) return fail(DecodeError::kTooShort);
      if (p[0] == kRequestAll) {
        if (p.size() != 1) return fail(DecodeError::kTooLong);
        return {Message{DescriptorRequest{}}, DecodeError::kNone};
      }
      if (p[0] != kRequestBitmap) return fail(DecodeError::kBadField);
      if (p.size() < kRequestRangeHeaderBytes + 1) return fail(DecodeError::kTooShort);
      DescriptorRequest r;
      r.all = false;
      r.first_sid = get_u16(p, 1);
      r.count = get_u16(p, 3);
      if (r.count == 0 || r.first_sid + static_cast<std::uint32_t>(r.count) > 0x10000U)
        return fail(DecodeError::kBadField);
      if (p.size() - kRequestRangeHeaderBytes != (r.count + 7U) / 8U) return fail(DecodeError::kLengthMismatch);
      r.bitmap.assign(p.begin() + kRequestRangeHeaderBytes, p.end());
      return {Message{std::move(r)}, DecodeError::kNone};
    }
    default:
      return fail(DecodeError::kUnknownAmType);
  }
}

}  // namespace smartobj::core::protocol
