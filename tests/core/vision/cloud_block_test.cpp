#include "core/vision/cloud_block.hpp"

#include <gtest/gtest.h>

#include "core/common/rng.hpp"

namespace smartobj::core::vision {
namespace {

CloudEntry sample_entry(std::uint64_t seed) {
  auto rng = common::Rng::stream(seed, "entry");
  CloudEntry e;
  for (int i = 0; i < 128; ++i) e.descriptor.push_back(static_cast<std::uint8_t>(rng.uniform_int(256)));
  e.ref_dx = -37.25f;
  e.ref_dy = 101.5f;
  e.size = 12.375f;
  e.angle_deg = 271.0f;
  e.view_id = 17;
  e.view_distance_m = 3.0f;
  e.half_width = 120.5f;
  e.half_height = 88.25f;
  e.support = 4;
  return e;
}

TEST(CloudBlock, RoundTripKeepsEveryField) {
  const CloudEntry e = sample_entry(1);
  const auto bytes = encode_block(Method::kMobif, e);
  EXPECT_EQ(bytes.size(), block_size(Method::kMobif));
  EXPECT_LE(bytes.size(), kMaxBlockBytes);
  const BlockDecode d = decode_block(bytes);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.method, Method::kMobif);
  EXPECT_EQ(d.entry.descriptor, e.descriptor);
  EXPECT_FLOAT_EQ(d.entry.ref_dx, e.ref_dx);
  EXPECT_FLOAT_EQ(d.entry.ref_dy, e.ref_dy);
  EXPECT_FLOAT_EQ(d.entry.size, e.size);
  EXPECT_NEAR(d.entry.angle_deg, e.angle_deg, 0.01);
  EXPECT_EQ(d.entry.view_id, e.view_id);
  EXPECT_FLOAT_EQ(d.entry.view_distance_m, e.view_distance_m);
  EXPECT_FLOAT_EQ(d.entry.half_width, e.half_width);
  EXPECT_FLOAT_EQ(d.entry.half_height, e.half_height);
  EXPECT_EQ(d.entry.support, e.support);
}

TEST(CloudBlock, EveryMethodFitsSevenFragments) {
  for (Method m : {Method::kMobif, Method::kSift, Method::kOrb, Method::kAkaze}) EXPECT_LE(block_size(m), kMaxBlockBytes);
}

TEST(CloudBlock, CorruptedBlocksAreRejectedWithAReason) {
  const auto good = encode_block(Method::kMobif, sample_entry(2));
  auto flipped = good;
  flipped[40] ^= 0x10;
  EXPECT_NE(decode_block(flipped).error.find("CRC"), std::string::npos);
  auto truncated = good;
  truncated.resize(100);
  EXPECT_FALSE(decode_block(truncated).ok);
  EXPECT_FALSE(decode_block(truncated).error.empty());
  auto version = good;
  version[0] = 9;
  EXPECT_NE(decode_block(version).error.find("version"), std::string::npos);
  auto method = good;
  method[1] = 42;
  EXPECT_NE(decode_block(method).error.find("method"), std::string::npos);
  EXPECT_FALSE(decode_block(nullptr, 0).ok);
  std::vector<std::uint8_t> too_long(200, 0);
  EXPECT_FALSE(decode_block(too_long).ok);
}

TEST(CloudBlock, RandomBytesNeverDecodeOrCrash) {
  auto rng = common::Rng::stream(3, "fuzz");
  int accepted = 0;
  for (int t = 0; t < 2000; ++t) {
    std::vector<std::uint8_t> b(rng.uniform_int(190));
    for (auto& x : b) x = static_cast<std::uint8_t>(rng.uniform_int(256));
    if (!b.empty() && rng.bernoulli(0.5)) b[0] = kBlockVersion;
    accepted += decode_block(b).ok ? 1 : 0;
  }
  EXPECT_EQ(accepted, 0);
}

TEST(CloudBlock, CloudSurvivesBlocksAndSkipsBadOnes) {
  DescriptorCloud cloud;
  cloud.method = Method::kSift;
  for (int i = 0; i < 5; ++i) cloud.entries.push_back(sample_entry(10 + static_cast<std::uint64_t>(i)));
  auto blocks = cloud_to_blocks(cloud, 100);
  ASSERT_EQ(blocks.size(), 5u);
  EXPECT_EQ(blocks[3].sid, 103);
  blocks[2].data[7] ^= 0xFF;
  blocks.push_back({999, encode_block(Method::kOrb, [] {
                      CloudEntry e;
                      e.descriptor.assign(32, 1);
                      e.size = 3;
                      e.view_distance_m = 1;
                      return e;
                    }())});
  const CloudDecode d = cloud_from_blocks(blocks);
  EXPECT_EQ(d.cloud.method, Method::kSift);
  EXPECT_EQ(d.cloud.size(), 4u);
  ASSERT_EQ(d.rejected.size(), 2u);
  EXPECT_NE(d.rejected[0].find("SID 102"), std::string::npos);
  EXPECT_NE(d.rejected[1].find("SID 999"), std::string::npos);
}

}  // namespace
}  // namespace smartobj::core::vision
