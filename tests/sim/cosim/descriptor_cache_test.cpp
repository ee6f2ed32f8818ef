// A damaged descriptor cache file is never used: each way a file gets damaged in practice (lines swapped by
// hand, a flipped digit, a cut-short write, a directory in its place, temporary files of a killed builder) is
// detected, named with the file in StoredBlocks::cache_note, and the cloud rebuilt.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/cosim/descriptor_store.hpp"
#include "sim/cosim/scene_setup.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/slurp.hpp"

namespace smartobj::sim::cosim {
namespace {

namespace fs = std::filesystem;

class DescriptorCache : public ::testing::Test {
 protected:
  DescriptorCache()
      : scenario_(scenario::load_scenario_from_string(
            "world: {bounds: {min: [0, 0], max: [4, 4]}}\n"
            "objects:\n"
            "  - {name: mug, mote_id: 1, pose: {x: 1, y: 1}, shape: cylinder, diameter_m: 0.22, height_m: 0.26,"
            " texture: mug}\n"
            "robot: {start: {x: 2, y: 1}}\n",
            "inline.yaml")),
        scene_(scene_from_scenario(scenario_)),
        camera_(camera_config(scenario_)) {
    settings_.distances_m = {1.0};  // two views: a real cloud of several blocks, cheap enough for a unit test
    settings_.step_rad = 3.14159;
  }

  StoredBlocks fetch() const { return descriptor_blocks(scene_.objects[0], camera_, settings_, dir_.path()); }

  // The cache file after a first fetch has filled it.
  fs::path filled() {
    const StoredBlocks first = fetch();
    EXPECT_FALSE(first.from_cache);
    EXPECT_TRUE(first.cache_note.empty()) << first.cache_note;
    EXPECT_GE(first.blocks.size(), 2u);
    reference_ = first.blocks;
    return first.cache_file;
  }

  static std::vector<std::string> lines(const fs::path& file) {
    std::istringstream in(test::slurp(file));
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  static void write(const fs::path& file, const std::vector<std::string>& lines) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    for (const auto& l : lines) out << l << "\n";
  }
  static std::size_t first_block_line(const std::vector<std::string>& l) {
    return static_cast<std::size_t>(std::find(l.begin(), l.end(), "sid,data") - l.begin()) + 1;
  }

  // The damaged file is named with its reason, the cloud rebuilt equal to the original, and the file repaired.
  void expect_rebuilt(const fs::path& file, const std::string& reason) {
    const StoredBlocks again = fetch();
    EXPECT_FALSE(again.from_cache);
    EXPECT_NE(again.cache_note.find(file.string()), std::string::npos) << again.cache_note;
    EXPECT_NE(again.cache_note.find(reason), std::string::npos) << again.cache_note;
    EXPECT_NE(again.cache_note.find("rebuilt"), std::string::npos) << again.cache_note;
    ASSERT_EQ(again.blocks.size(), reference_.size());
    for (std::size_t i = 0; i < reference_.size(); ++i) EXPECT_EQ(again.blocks[i].bytes, reference_[i].bytes);
    const StoredBlocks repaired = fetch();
    EXPECT_TRUE(repaired.from_cache);
    EXPECT_TRUE(repaired.cache_note.empty()) << repaired.cache_note;
  }

  test::ScratchDir dir_;
  scenario::Scenario scenario_;
  camera::Scene scene_;
  camera::CameraConfig camera_;
  scenario::DescriptorConfig settings_;
  std::vector<core::mote::DescriptorBlock> reference_;
};

TEST_F(DescriptorCache, AnIntactFileIsUsed) {
  const fs::path file = filled();
  const StoredBlocks again = fetch();
  EXPECT_TRUE(again.from_cache);
  EXPECT_EQ(again.cache_file, file.string());
  EXPECT_TRUE(again.cache_note.empty());
}

TEST_F(DescriptorCache, TwoSwappedBlockLinesAreRebuilt) {
  const fs::path file = filled();
  auto l = lines(file);
  const std::size_t first = first_block_line(l);
  std::swap(l[first], l[first + 1]);
  write(file, l);
  expect_rebuilt(file, "out of order");
}

TEST_F(DescriptorCache, AFlippedHexDigitIsRebuilt) {
  const fs::path file = filled();
  auto l = lines(file);
  std::string& line = l[first_block_line(l) + 1];
  char& digit = line[line.size() / 2];
  digit = digit == '0' ? '1' : '0';
  write(file, l);
  expect_rebuilt(file, "block SID 1");
}

TEST_F(DescriptorCache, AFileCutAtALineIsRebuilt) {
  const fs::path file = filled();
  auto l = lines(file);
  l.resize(first_block_line(l) + 1);  // the header and one whole block: every line well-formed
  write(file, l);
  expect_rebuilt(file, "cut short");
}

TEST_F(DescriptorCache, AFileCutMidLineIsRebuilt) {
  const fs::path file = filled();
  const std::string text = test::slurp(file);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() / 2);
  expect_rebuilt(file, "line ");
}

TEST_F(DescriptorCache, AnEmptyFileIsRebuilt) {
  const fs::path file = filled();
  std::ofstream(file, std::ios::binary | std::ios::trunc);
  expect_rebuilt(file, "no 'sid,data' header");
}

// A directory where the file should be: the cloud is built and used from memory, the message says both, and no
// temporary file is left behind.
TEST_F(DescriptorCache, ADirectoryInTheFilesPlaceIsNamedAndLeavesNothing) {
  const fs::path file = filled();
  fs::remove(file);
  fs::create_directories(file / "inside");
  const StoredBlocks got = fetch();
  EXPECT_FALSE(got.from_cache);
  EXPECT_EQ(got.blocks.size(), reference_.size());
  EXPECT_NE(got.cache_note.find(file.string() + ": not a regular file"), std::string::npos) << got.cache_note;
  EXPECT_NE(got.cache_note.find("not stored"), std::string::npos) << got.cache_note;
  for (const auto& e : fs::directory_iterator(dir_.path()))
    EXPECT_EQ(e.path().string().find(".partial-"), std::string::npos) << e.path();
}

// What kill -9 during a build leaves is removed by the next build; a live process's file is kept.
TEST_F(DescriptorCache, TemporaryFilesOfDeadBuildersAreRemoved) {
  const fs::path file = filled();
  const fs::path dead = file.string() + ".partial-99999999";  // above any pid_max: no such process
  const fs::path other_dead = dir_.path() / "other-0123.blocks.partial-99999998";
  const fs::path live = file.string() + ".partial-" + std::to_string(::getppid());
  for (const fs::path& p : {dead, other_dead, live}) std::ofstream(p) << "sid,data\n0,00\n";
  fs::remove(file);  // so the next fetch builds
  const StoredBlocks got = fetch();
  EXPECT_FALSE(got.from_cache);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(other_dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fetch().from_cache);
}

}  // namespace
}  // namespace smartobj::sim::cosim
