#pragma once
// A cloud entry as one mote block: an opaque byte string of at most kMaxBlockBytes (7 fragments x 26
// data bytes), identified on the air by a 16-bit SID that the protocol layer carries. Layout (v1,
// little-endian):
//   0      version (1)
//   1      method id (features.hpp Method)
//   2      descriptor length n (must equal the method's)
//   3..    descriptor (n bytes)
//   then   int16 ref_dx*4, int16 ref_dy*4     (px, quarter-pixel)
//          uint16 size*8                       (px, 1/8 px, > 0)
//          uint16 angle*65536/360              (deg)
//          uint8 view_id, uint16 distance_mm (> 0)
//          uint16 half_width*4, uint16 half_height*4
//          uint8 support (saturated at 255)
//          uint16 CRC-16/CCITT-FALSE of all preceding bytes
// A MoBIF/SIFT block is 149 bytes, ORB 53, AKAZE 82.
#include <cstdint>
#include <string>
#include <vector>

#include "core/vision/descriptor_cloud.hpp"

namespace smartobj::core::vision {

inline constexpr std::size_t kMaxBlockBytes = 182;
inline constexpr std::uint8_t kBlockVersion = 1;

struct Block {
  std::uint16_t sid = 0;
  std::vector<std::uint8_t> data;
};

// Encoded size of one block of `method`.
std::size_t block_size(Method method);

std::vector<std::uint8_t> encode_block(Method method, const CloudEntry& entry);

struct BlockDecode {
  bool ok = false;
  Method method = Method::kMobif;
  CloudEntry entry;
  std::string error;  // why it was rejected (empty when ok)
};
BlockDecode decode_block(const std::uint8_t* data, std::size_t size);
inline BlockDecode decode_block(const std::vector<std::uint8_t>& data) { return decode_block(data.data(), data.size()); }

// SIDs first_sid, first_sid+1, ... in cloud order (most useful first after apply_budget).
std::vector<Block> cloud_to_blocks(const DescriptorCloud& cloud, std::uint16_t first_sid = 0);

struct CloudDecode {
  DescriptorCloud cloud;
  std::vector<std::string> rejected;  // one message per rejected block, naming its SID
};
// Rebuilds a (possibly partial) cloud from whatever blocks arrived; bad blocks are skipped with a reason.
// Blocks of another method than the first valid one are rejected.
CloudDecode cloud_from_blocks(const std::vector<Block>& blocks);

std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t size);

}  // namespace smartobj::core::vision
