// The clouds of a run are fetched in parallel: the blocks are those of a build on one thread, an object whose
// cloud shares another's key gets the same blocks without a second build, and the cache is filled.
#include "sim/cosim/cloud_prefetch.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "sim/cosim/descriptor_store.hpp"
#include "sim/cosim/scene_setup.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::cosim {
namespace {

// Three smart objects, two of them alike (same shape, size and texture); two views each, so the test is cheap.
scenario::Scenario three_objects() {
  return scenario::load_scenario_from_string(
      "world: {bounds: {min: [0, 0], max: [4, 4]}}\n"
      "objects:\n"
      "  - {name: mug_a, mote_id: 1, pose: {x: 1, y: 1}, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}\n"
      "  - {name: box, mote_id: 2, pose: {x: 3, y: 3}, shape: box, size_m: [0.2, 0.3], height_m: 0.3, texture: cereal_box}\n"
      "  - {name: mug_b, mote_id: 3, pose: {x: 3, y: 1}, shape: cylinder, diameter_m: 0.22, height_m: 0.26, texture: mug}\n"
      "robot: {start: {x: 2, y: 2}}\n"
      "mission: {descriptors: {distances_m: [1.0], step: 3.14159}}\n",
      "inline.yaml");
}

TEST(CloudPrefetch, ParallelFetchGivesTheOneThreadBlocksAndBuildsAlikeObjectsOnce) {
  const scenario::Scenario s = three_objects();
  const camera::Scene scene = scene_from_scenario(s);
  const camera::CameraConfig camera = camera_config(s);
  const test::ScratchDir scratch;
  const std::filesystem::path dir = scratch.path();
  std::ostringstream log;
  CloudProgress progress(&log, 3);
  const CloudsByObject parallel = fetch_clouds(s, scene, camera, dir, progress, 2);
  ASSERT_EQ(parallel.size(), 3u);
  for (const auto& [name, blocks] : parallel) EXPECT_FALSE(blocks.empty()) << name;
  // mug_a and mug_b share a key: one build, one cache file, the same blocks.
  EXPECT_EQ(format_block_file(parallel.at("mug_a"), ""), format_block_file(parallel.at("mug_b"), ""));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& f : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2u);
  const std::string report = log.str();
  EXPECT_EQ(std::count(report.begin(), report.end(), '\n'), 2) << report;  // two clouds built, no total (not finished)
  EXPECT_NE(report.find("descriptor cloud 2/2 ("), std::string::npos) << report;  // counted by cloud, not by object

  CloudProgress silent(nullptr, 3);
  const CloudsByObject one_thread = fetch_clouds(s, scene, camera, std::nullopt, silent, 1);
  for (const auto& [name, blocks] : one_thread)
    EXPECT_EQ(format_block_file(blocks, ""), format_block_file(parallel.at(name), "")) << name;
}

}  // namespace
}  // namespace smartobj::sim::cosim
