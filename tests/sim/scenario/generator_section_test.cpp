// A scenario's generator: section: the building generated at load time, the file's other sections laid over it,
// and the errors that name what was wrong and where.
#include <gtest/gtest.h>

#include "sim/generator/generate_scenario.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace smartobj::sim::scenario {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    load_scenario_from_string(yaml, "gen.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(GeneratorSection, TheExampleLoadsAsTheBuildingItsSettingsGenerate) {
  const Scenario s = load_scenario("scenarios/generated.yaml");
  generator::GeneratorConfig c;
  c.seed = 7;
  c.rooms = 5;
  const Scenario plain = load_scenario_from_string(generator::generate_scenario(c), "plain.yaml");
  EXPECT_EQ(s.name, "generated");  // named after its file, not after the seed
  ASSERT_EQ(s.walls.size(), plain.walls.size());
  for (std::size_t i = 0; i < s.walls.size(); ++i) EXPECT_EQ(s.walls[i].points.size(), plain.walls[i].points.size());
  ASSERT_EQ(s.objects.size(), plain.objects.size());
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    EXPECT_EQ(s.objects[i].name, plain.objects[i].name);
    EXPECT_EQ(s.objects[i].pose.x, plain.objects[i].pose.x);
    EXPECT_EQ(s.objects[i].pose.y, plain.objects[i].pose.y);
  }
  EXPECT_EQ(s.robot.start.x, plain.robot.start.x);
  EXPECT_EQ(s.run.duration_s, plain.run.duration_s);  // the file's run: gives only the seed
  EXPECT_EQ(s.run.seed, 1U);
  EXPECT_TRUE(s.mission.has_value());
}

TEST(GeneratorSection, TheFilesSectionsMergeKeyByKeyOverTheGeneratedOnes) {
  const Scenario s = load_scenario_from_string(
      "generator: {seed: 2}\nrun: {duration_s: 60}\nrobot: {camera_mount: {z_m: 0.8}}\nmission: {viewpoints: 2}\n",
      "gen.yaml");
  generator::GeneratorConfig c;
  c.seed = 2;
  const Scenario plain = load_scenario_from_string(generator::generate_scenario(c), "plain.yaml");
  EXPECT_EQ(s.run.duration_s, 60);
  EXPECT_EQ(s.run.seed, plain.run.seed);
  EXPECT_EQ(s.robot.camera_mount.z_m, 0.8);
  EXPECT_EQ(s.robot.camera_mount.pitch, plain.robot.camera_mount.pitch);  // the generated mount's other keys
  EXPECT_EQ(s.robot.start.x, plain.robot.start.x);
  ASSERT_TRUE(s.mission.has_value());
  EXPECT_EQ(s.mission->viewpoints, 2);
  // An empty section generates the defaults.
  EXPECT_EQ(load_scenario_from_string("generator: {}\n", "gen.yaml").objects.size(), plain.objects.size());
}

TEST(GeneratorSection, WorldOrObjectsBesideItIsAnErrorNamingBoth) {
  const std::string world = error_of("generator: {seed: 2}\nworld: {bounds: {min: [0, 0], max: [5, 5]}}\n");
  EXPECT_NE(world.find("gen.yaml:2:1"), std::string::npos) << world;
  EXPECT_NE(world.find("world"), std::string::npos) << world;
  EXPECT_NE(world.find("generator"), std::string::npos) << world;
  const std::string objects = error_of("objects: []\ngenerator: {seed: 2}\n");
  EXPECT_NE(objects.find("gen.yaml:1:1: error: objects"), std::string::npos) << objects;
  EXPECT_NE(objects.find("generator"), std::string::npos) << objects;
}

TEST(GeneratorSection, BadSettingsAreLocatedErrors) {
  const std::string range = error_of("run: {seed: 1}\ngenerator: {seed: 2, rooms: 40}\n");
  EXPECT_NE(range.find("gen.yaml:2:"), std::string::npos) << range;
  EXPECT_NE(range.find("generator.rooms"), std::string::npos) << range;
  const std::string typo = error_of("generator: {seeds: 2}\n");
  EXPECT_NE(typo.find("did you mean 'seed'"), std::string::npos) << typo;
  const std::string lighting = error_of("generator: {lighting: dark}\n");
  EXPECT_NE(lighting.find("'normal' or 'dim'"), std::string::npos) << lighting;
  const std::string crowded = error_of("generator: {width_m: 6, height_m: 5, rooms: 6}\n");
  EXPECT_NE(crowded.find("gen.yaml:1:"), std::string::npos) << crowded;
  EXPECT_NE(crowded.find("generator: no draw cut the floor into 6 rooms"), std::string::npos) << crowded;
  // A bad key in the file's own sections keeps the file's line.
  const std::string run = error_of("generator: {seed: 2}\nrun:\n  duration_s: -5\n");
  EXPECT_NE(run.find("gen.yaml:3:"), std::string::npos) << run;
}

}  // namespace
}  // namespace smartobj::sim::scenario
