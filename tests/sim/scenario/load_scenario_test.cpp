// Valid scenarios load into the structs they describe: counts, defaults, unit conversions, paths.
#include "sim/scenario/load_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <yaml-cpp/yaml.h>

namespace smartobj::sim::scenario {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(LoadScenario, MinimalScenarioTakesEveryDefault) {
  const Scenario s = load_scenario("tests/sim/scenario/valid/minimal.yaml");
  const Robot defaults_robot;
  const scenario::Run defaults_run;
  EXPECT_EQ(s.name, "minimal");  // the file's stem when no name is given
  EXPECT_EQ(s.source_file, "tests/sim/scenario/valid/minimal.yaml");
  EXPECT_TRUE(s.walls.empty());
  EXPECT_TRUE(s.furniture.empty());
  EXPECT_TRUE(s.objects.empty());
  EXPECT_TRUE(s.route.waypoints.empty());
  EXPECT_EQ(s.materials.size(), 6u);  // the built-in ones
  EXPECT_DOUBLE_EQ(s.materials.at("concrete").loss_db, 12.0);
  EXPECT_EQ(s.robot.start.x, 1.0);
  EXPECT_EQ(s.robot.start.theta, 0.0);
  EXPECT_EQ(s.robot.wheel_base_m, defaults_robot.wheel_base_m);
  EXPECT_EQ(s.robot.wheel_radius_m, 0.0825);
  EXPECT_EQ(s.robot.max_wheel_speed_mps, 0.75);
  EXPECT_EQ(s.robot.encoder_ticks_per_rev, 500);
  EXPECT_EQ(s.robot.odometry_error.wheel_base_scale, 1.0);
  EXPECT_EQ(s.robot.odometry_error.wheel_sigma_per_sqrt_m, 0.0);
  EXPECT_EQ(s.robot.camera_mount.z_m, Robot{}.camera_mount.z_m);
  EXPECT_EQ(s.robot.mote_mount.z_m, 0.40);
  EXPECT_EQ(s.route.cruise_speed_mps, 0.4);
  EXPECT_EQ(s.run.duration_s, defaults_run.duration_s);
  EXPECT_EQ(s.run.physics_step_s, 0.01);
  EXPECT_EQ(s.run.seed, 1u);
  EXPECT_TRUE(s.run.outputs.map_png);
  EXPECT_FALSE(s.run.outputs.frames);
  EXPECT_FALSE(s.run.outputs.map_video);  // off unless asked for
  // Where robot.start was written, for errors found later.
  EXPECT_EQ(s.robot.where.line, 5);
  EXPECT_EQ(s.robot.where.column, 10);
}

TEST(LoadScenario, OfficeHasTheRoomsObjectsAndRouteOfTheIssue) {
  const Scenario s = load_scenario("scenarios/office.yaml");
  // Counts are compared with the file's own lists (read raw), so tuning office.yaml does not break this.
  const YAML::Node raw = YAML::LoadFile("scenarios/office.yaml");
  EXPECT_EQ(s.name, "office");
  EXPECT_EQ(s.walls.size(), raw["world"]["walls"].size());
  EXPECT_EQ(s.furniture.size(), raw["world"]["furniture"].size());
  EXPECT_EQ(s.objects.size(), raw["objects"].size());
  EXPECT_EQ(s.route.waypoints.size(), raw["route"]["waypoints"].size());
  // What the reference scenario must be: about 10 m x 8 m, rooms, 8 smart objects and at least 12 dummies.
  EXPECT_EQ(s.bounds.max.x - s.bounds.min.x, 10.0);
  EXPECT_EQ(s.bounds.max.y - s.bounds.min.y, 8.0);
  EXPECT_GE(s.walls.size(), 3u);
  EXPECT_GE(s.furniture.size(), 4u);
  std::size_t smart = 0;
  for (const SceneObject& o : s.objects) smart += o.is_smart() ? 1 : 0;
  EXPECT_EQ(smart, 8u);
  EXPECT_GE(s.objects.size() - smart, 12u);
  EXPECT_GE(s.route.waypoints.size(), 3u);
  // Spot checks of parsing against the raw text.
  EXPECT_EQ(s.walls[0].closed, static_cast<bool>(raw["world"]["walls"][0]["polygon"]));
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const YAML::Node o = raw["objects"][i];
    EXPECT_EQ(s.objects[i].name, o["name"].as<std::string>());
    EXPECT_EQ(s.objects[i].is_smart(), static_cast<bool>(o["mote_id"]));
    const bool cylinder = o["shape"] && o["shape"].as<std::string>() == "cylinder";
    EXPECT_EQ(s.objects[i].shape, cylinder ? Shape::kCylinder : Shape::kBox);
    if (cylinder) {
      EXPECT_EQ(s.objects[i].size_y_m, o["diameter_m"].as<double>());
    }
  }
  EXPECT_EQ(s.run.seed, raw["run"]["seed"].as<std::uint64_t>());
}

TEST(LoadScenario, DegreesBecomeRadiansAndAnglesAreWrapped) {
  const Scenario s = load_scenario("tests/sim/scenario/valid/textured.yaml");
  EXPECT_NEAR(s.objects[0].pose.theta, -kPi / 2, 1e-15);  // 270 degrees, wrapped into (-pi, pi]
  EXPECT_NEAR(s.robot.start.theta, -kPi / 4, 1e-15);
  EXPECT_EQ(s.furniture[0].pose.theta, -0.25);  // radians are taken as they are
  EXPECT_NEAR(s.robot.camera_mount.pitch, -10.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(s.robot.camera_mount.yaw, 0.1);
  EXPECT_EQ(s.robot.camera_mount.z_m, Robot{}.camera_mount.z_m);  // unspecified mount fields keep their defaults
}

TEST(LoadScenario, RelativeTextureFileResolvesAgainstTheScenarioFolder) {
  const std::filesystem::path expected =
      std::filesystem::weakly_canonical(std::filesystem::absolute("tests/sim/scenario/valid/textures/label.png"));
  const Scenario s = load_scenario("tests/sim/scenario/valid/textured.yaml");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].texture_file, expected.string());
  EXPECT_TRUE(s.objects[0].texture.empty());
  EXPECT_TRUE(std::filesystem::path(s.objects[0].texture_file).is_absolute());
  EXPECT_EQ(s.objects[1].texture, "metal");
  EXPECT_TRUE(s.objects[1].texture_file.empty());

  // The same text loaded as if it lived elsewhere no longer finds the file: resolution follows the file.
  EXPECT_THROW(load_scenario_from_string("world: {bounds: {min: [0, 0], max: [1, 1]}}\n"
                                         "objects: [{name: p, pose: {x: 0.5, y: 0.5}, size_m: [0.1, 0.1], "
                                         "height_m: 0.1, texture_file: textures/label.png}]\n"
                                         "robot: {start: {x: 0.5, y: 0.5}}\n",
                                         "tests/sim/scenario/elsewhere.yaml"),
               ScenarioError);
  // ...and finds it from the right folder, whatever the current directory's relation to it.
  const Scenario from_abs = load_scenario(std::filesystem::absolute("tests/sim/scenario/valid/textured.yaml").string());
  EXPECT_EQ(from_abs.objects[0].texture_file, expected.string());
}

TEST(LoadScenario, ExplicitValuesOverrideDefaults) {
  const Scenario s = load_scenario("tests/sim/scenario/valid/textured.yaml");
  EXPECT_EQ(s.name, "textured");
  EXPECT_EQ(s.materials.size(), 7u);
  EXPECT_EQ(s.materials.at("plasterboard").loss_db, 3.5);
  EXPECT_EQ(s.walls[0].material, "plasterboard");
  EXPECT_EQ(s.objects[0].mote_id, std::uint16_t{65534});
  EXPECT_FALSE(s.objects[1].mote_id.has_value());
  EXPECT_EQ(s.furniture[0].texture, "wood");
  EXPECT_EQ(s.furniture[0].height_m, 0.75);
  EXPECT_EQ(s.robot.odometry_error.wheel_sigma_per_sqrt_m, 0.02);
  EXPECT_EQ(s.route.cruise_speed_mps, 0.30000000000000004);
  EXPECT_EQ(s.run.seed, 424242u);
  EXPECT_EQ(s.run.physics_step_s, 0.005);
  EXPECT_FALSE(s.run.outputs.map_png);
  EXPECT_FALSE(s.run.outputs.frames);
  EXPECT_TRUE(s.run.outputs.events.empty());
  EXPECT_TRUE(s.run.outputs.map_video);
  EXPECT_EQ(s.run.outputs.map_video_period_s, 2.5);
}

TEST(LoadScenario, TextureVariantDefaultsToTheDesignAndIsReadForObjectsAndFurniture) {
  const Scenario s = load_scenario("tests/sim/scenario/valid/textured.yaml");
  EXPECT_EQ(s.objects[0].texture_variant, 0);  // a texture_file: no variant
  EXPECT_EQ(s.objects[1].texture_variant, 1000);
  EXPECT_EQ(s.furniture[0].texture_variant, 2);
  const Scenario minimal = load_scenario("tests/sim/scenario/valid/minimal.yaml");
  for (const auto& o : minimal.objects) EXPECT_EQ(o.texture_variant, 0) << o.name;
}

TEST(LoadScenario, KnownTexturesRestrictNamesWithASuggestion) {
  LoadConfig options;
  options.known_textures = {"mug", "metal", "book"};
  try {
    load_scenario_from_string("world: {bounds: {min: [0, 0], max: [1, 1]}}\n"
                              "objects: [{name: p, pose: {x: 0.5, y: 0.5}, size_m: [0.1, 0.1], height_m: 0.1, "
                              "texture: metl}]\n"
                              "robot: {start: {x: 0.5, y: 0.5}}\n",
                              "inline.yaml", options);
    FAIL() << "an unknown texture name was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.message(), "objects[0].texture: unknown built-in texture 'metl' (did you mean 'metal'?)");
  }
}

}  // namespace
}  // namespace smartobj::sim::scenario
