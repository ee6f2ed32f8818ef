// The descriptor cache's file format and key: a damaged file must never be taken for a cloud, and the key
// must change with anything the blocks depend on.
#include "sim/cosim/descriptor_store.hpp"

#include <gtest/gtest.h>

namespace smartobj::sim::cosim {
namespace {

TEST(DescriptorStore, BlockFileRoundTrips) {
  const std::vector<core::mote::DescriptorBlock> blocks{{0, {1, 2, 255}}, {1, {0}}, {2, {}}};
  std::vector<core::mote::DescriptorBlock> with_bytes(blocks.begin(), blocks.begin() + 2);
  const auto parsed = parse_block_file(format_block_file(with_bytes, "test"));
  ASSERT_TRUE(parsed);
  ASSERT_EQ(parsed->size(), 2u);
  EXPECT_EQ((*parsed)[0].sid, 0);
  EXPECT_EQ((*parsed)[0].bytes, (std::vector<std::uint8_t>{1, 2, 255}));
  EXPECT_EQ((*parsed)[1].bytes, (std::vector<std::uint8_t>{0}));
}

TEST(DescriptorStore, DamagedFilesAreRejected) {
  for (const char* text : {"", "# only a comment\n", "sid,data\n1,0g\n", "sid,data\n1,abc\n", "sid,data\n70000,00\n",
                           "sid,data\nx,00\n", "sid,data\n1\n", "sid,data\n,00\n", "id,data\n1,00\n"})
    EXPECT_FALSE(parse_block_file(text)) << text;
}

TEST(DescriptorStore, KeyChangesWithEveryInput) {
  camera::Solid o;
  o.name = "mug";
  o.texture = camera::TextureSpec::named("mug");
  camera::CameraConfig c;
  scenario::DescriptorConfig d;
  const std::string base = descriptor_key(o, c, d);
  EXPECT_EQ(base, descriptor_key(o, c, d));
  camera::Solid o2 = o;
  o2.texture = camera::TextureSpec::named("mug_lookalike");
  EXPECT_NE(base, descriptor_key(o2, c, d));
  camera::CameraConfig c2 = c;
  c2.mount.height += 0.1;
  EXPECT_NE(base, descriptor_key(o, c2, d));
  scenario::DescriptorConfig d2 = d;
  d2.budget_bytes /= 2;
  EXPECT_NE(base, descriptor_key(o, c, d2));
  d2 = d;
  d2.method = core::vision::Method::kSift;
  EXPECT_NE(base, descriptor_key(o, c, d2));
}

}  // namespace
}  // namespace smartobj::sim::cosim
