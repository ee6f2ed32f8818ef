#include "core/vision/cloud_block.hpp"

#include <algorithm>
#include <cmath>

namespace smartobj::core::vision {
namespace {

constexpr std::size_t kHeader = 3;
constexpr std::size_t kTrailer = 2 + 2 + 2 + 2 + 1 + 2 + 2 + 2 + 1 + 2;  // fields after the descriptor

void put16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}
std::uint16_t get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

std::uint16_t quantise_u16(double v) { return static_cast<std::uint16_t>(std::clamp(std::lround(v), 0L, 65535L)); }
std::uint16_t quantise_s16(double v) {
  return static_cast<std::uint16_t>(static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L)));
}

bool known_method(std::uint8_t id) { return id <= static_cast<std::uint8_t>(Method::kAkaze); }

}  // namespace

std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t size) {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (data[i] << 8));
    for (int b = 0; b < 8; ++b)
      crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
  }
  return crc;
}

std::size_t block_size(Method method) {
  return kHeader + static_cast<std::size_t>(method_descriptor_bytes(method)) + kTrailer;
}

std::vector<std::uint8_t> encode_block(Method method, const CloudEntry& e) {
  const int n = method_descriptor_bytes(method);
  CV_Assert(static_cast<int>(e.descriptor.size()) == n);
  std::vector<std::uint8_t> out;
  out.reserve(block_size(method));
  out.push_back(kBlockVersion);
  out.push_back(static_cast<std::uint8_t>(method));
  out.push_back(static_cast<std::uint8_t>(n));
  out.insert(out.end(), e.descriptor.begin(), e.descriptor.end());
  put16(out, quantise_s16(e.ref_dx * 4.0));
  put16(out, quantise_s16(e.ref_dy * 4.0));
  put16(out, std::max<std::uint16_t>(1, quantise_u16(e.size * 8.0)));
  double a = std::fmod(e.angle_deg, 360.0);
  if (a < 0) a += 360.0;
  put16(out, static_cast<std::uint16_t>(std::lround(a * 65536.0 / 360.0) & 0xFFFF));
  out.push_back(e.view_id);
  put16(out, std::max<std::uint16_t>(1, quantise_u16(e.view_distance_m * 1000.0)));
  put16(out, quantise_u16(e.half_width * 4.0));
  put16(out, quantise_u16(e.half_height * 4.0));
  out.push_back(static_cast<std::uint8_t>(std::min<int>(e.support, 255)));
  put16(out, crc16_ccitt(out.data(), out.size()));
  CV_Assert(out.size() == block_size(method) && out.size() <= kMaxBlockBytes);
  return out;
}

BlockDecode decode_block(const std::uint8_t* p, std::size_t size) {
  BlockDecode r;
  auto fail = [&](std::string why) {
    r.error = std::move(why);
    return r;
  };
  if (p == nullptr || size < kHeader + kTrailer) return fail("block too short (" + std::to_string(size) + " bytes)");
  if (size > kMaxBlockBytes) return fail("block too long (" + std::to_string(size) + " bytes > 182)");
  if (p[0] != kBlockVersion) return fail("unknown block version " + std::to_string(p[0]));
  if (!known_method(p[1])) return fail("unknown method id " + std::to_string(p[1]));
  const Method m = static_cast<Method>(p[1]);
  const int n = method_descriptor_bytes(m);
  if (p[2] != n)
    return fail("descriptor length " + std::to_string(p[2]) + " does not match method " +
                std::string(method_name(m)) + " (" + std::to_string(n) + ")");
  if (size != block_size(m))
    return fail("block length " + std::to_string(size) + " != " + std::to_string(block_size(m)) + " for method " +
                std::string(method_name(m)));
  const std::uint16_t crc = get16(p + size - 2);
  if (crc != crc16_ccitt(p, size - 2)) return fail("CRC mismatch (corrupted block)");
  const std::uint8_t* q = p + kHeader;
  r.entry.descriptor.assign(q, q + n);
  q += n;
  r.entry.ref_dx = static_cast<std::int16_t>(get16(q)) / 4.0f;
  r.entry.ref_dy = static_cast<std::int16_t>(get16(q + 2)) / 4.0f;
  const std::uint16_t size8 = get16(q + 4);
  r.entry.angle_deg = static_cast<float>(get16(q + 6) * 360.0 / 65536.0);
  r.entry.view_id = q[8];
  const std::uint16_t dist_mm = get16(q + 9);
  r.entry.half_width = get16(q + 11) / 4.0f;
  r.entry.half_height = get16(q + 13) / 4.0f;
  r.entry.support = q[15];
  if (size8 == 0) return fail("keypoint size is zero");
  if (dist_mm == 0) return fail("reference distance is zero");
  r.entry.size = size8 / 8.0f;
  r.entry.view_distance_m = dist_mm / 1000.0f;
  r.method = m;
  r.ok = true;
  return r;
}

std::vector<Block> cloud_to_blocks(const DescriptorCloud& cloud, std::uint16_t first_sid) {
  std::vector<Block> out;
  out.reserve(cloud.entries.size());
  std::uint16_t sid = first_sid;
  for (const auto& e : cloud.entries) out.push_back({sid++, encode_block(cloud.method, e)});
  return out;
}

CloudDecode cloud_from_blocks(const std::vector<Block>& blocks) {
  CloudDecode r;
  bool have_method = false;
  for (const auto& b : blocks) {
    BlockDecode d = decode_block(b.data);
    if (!d.ok) {
      r.rejected.push_back("block SID " + std::to_string(b.sid) + ": " + d.error);
      continue;
    }
    if (!have_method) {
      r.cloud.method = d.method;
      have_method = true;
    } else if (d.method != r.cloud.method) {
      r.rejected.push_back("block SID " + std::to_string(b.sid) + ": method " + std::string(method_name(d.method)) +
                           " differs from the cloud's " + std::string(method_name(r.cloud.method)));
      continue;
    }
    r.cloud.entries.push_back(std::move(d.entry));
  }
  return r;
}

}  // namespace smartobj::core::vision
