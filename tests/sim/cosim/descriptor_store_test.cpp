// The descriptor cache's file format and key: a damaged file must never be taken for a cloud, and the key
// must change with anything the blocks depend on.
#include "sim/cosim/descriptor_store.hpp"

#include <gtest/gtest.h>

#include "sim/cosim/scene_setup.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace smartobj::sim::cosim {
namespace {

TEST(DescriptorStore, BlockFileRoundTrips) {
  const std::vector<core::mote::DescriptorBlock> blocks{{0, {1, 2, 255}}, {1, {0}}, {2, {}}};
  std::vector<core::mote::DescriptorBlock> with_bytes(blocks.begin(), blocks.begin() + 2);
  const auto parsed = parse_block_file(format_block_file(with_bytes, "test"));
  ASSERT_TRUE(parsed) << parsed.error;
  ASSERT_EQ(parsed.blocks.size(), 2u);
  EXPECT_EQ(parsed.blocks[0].sid, 0);
  EXPECT_EQ(parsed.blocks[0].bytes, (std::vector<std::uint8_t>{1, 2, 255}));
  EXPECT_EQ(parsed.blocks[1].bytes, (std::vector<std::uint8_t>{0}));
  EXPECT_TRUE(parse_block_file(format_block_file({}, "")));  // an empty cloud is still a whole file
}

TEST(DescriptorStore, DamagedFilesAreRejectedWithTheirLine) {
  for (const char* text : {"", "# only a comment\n", "sid,data\n1,0g\nend,1\n", "sid,data\n1,abc\nend,1\n",
                           "sid,data\n70000,00\nend,1\n", "sid,data\nx,00\nend,1\n", "sid,data\n1\nend,1\n",
                           "sid,data\n,00\nend,1\n", "id,data\n1,00\nend,1\n", "sid,data\n0,00\nend,x\n",
                           "sid,data\n0,00\nend,1\n1,00\n"}) {
    const BlockFile f = parse_block_file(text);
    EXPECT_FALSE(f) << text;
    EXPECT_EQ(f.error.rfind("line ", 0), 0u) << f.error;
  }
}

// Cut at a line boundary, a file still parses line by line: only the closing count can tell.
TEST(DescriptorStore, AFileCutShortIsRejected) {
  const std::string whole = format_block_file({{0, {1}}, {1, {2}}, {2, {3}}}, "");
  ASSERT_TRUE(parse_block_file(whole));
  const std::string no_end = whole.substr(0, whole.rfind("end,"));
  EXPECT_NE(parse_block_file(no_end).error.find("cut short"), std::string::npos) << parse_block_file(no_end).error;
  std::string fewer = whole;
  fewer.erase(fewer.find("2,03\n"), 5);
  EXPECT_NE(parse_block_file(fewer).error.find("says 3 blocks and holds 2"), std::string::npos)
      << parse_block_file(fewer).error;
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


// A scenario's texture_variant reaches the scene as the built-in texture's seed, and two variants of one
// design never share a cache entry nor a cloud: the robot must be able to tell two mugs apart.
TEST(DescriptorStore, TextureVariantsGetTheirOwnKeyAndCloud) {
  const scenario::Scenario s = scenario::load_scenario_from_string(
      "world: {bounds: {min: [0, 0], max: [4, 4]}}\n"
      "objects:\n"
      "  - {name: mug_a, mote_id: 1, pose: {x: 1, y: 1}, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}\n"
      "  - {name: mug_b, mote_id: 2, pose: {x: 3, y: 3}, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug,"
      " texture_variant: 7}\n"
      "robot: {start: {x: 2, y: 1}}\n",
      "inline.yaml");
  const camera::Scene scene = scene_from_scenario(s);
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].texture.seed, 0u);
  EXPECT_EQ(scene.objects[1].texture.seed, 7u);
  const camera::CameraConfig c = camera_config(s);
  scenario::DescriptorConfig d;
  d.distances_m = {1.0};  // two views: enough to show the clouds differ, cheap enough for a unit test
  d.step_rad = 3.14159;
  EXPECT_NE(descriptor_key(scene.objects[0], c, d), descriptor_key(scene.objects[1], c, d));
  const StoredBlocks a = build_descriptor_blocks(scene.objects[0], c, d);
  const StoredBlocks b = build_descriptor_blocks(scene.objects[1], c, d);
  ASSERT_FALSE(a.blocks.empty());
  ASSERT_FALSE(b.blocks.empty());
  EXPECT_NE(format_block_file(a.blocks, ""), format_block_file(b.blocks, ""));
  // The same variant again gives the same bytes: the cloud is a function of the variant, not of the run.
  EXPECT_EQ(format_block_file(b.blocks, ""), format_block_file(build_descriptor_blocks(scene.objects[1], c, d).blocks, ""));
}

}  // namespace
}  // namespace smartobj::sim::cosim
