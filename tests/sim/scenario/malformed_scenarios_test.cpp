// Every file in malformed/ holds one defect; loading it must fail with a ScenarioError that points at
// the defect (file:line:column) and says what was wrong. The table is the specification.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "sim/scenario/load_scenario.hpp"

namespace smartobj::sim::scenario {
namespace {

constexpr const char* kDir = "tests/sim/scenario/malformed/";

struct Expected {
  const char* file;
  int line;
  int column;
  const char* message;  // a substring of ScenarioError::message()
};

// Locations are 1-based and name the offending key or value where the loader knows it; errors found
// after parsing (consistency checks) point at the entry they concern.
const Expected kCases[] = {
    // Wrong types.
    {"string_for_number.yaml", 6, 17, "robot.wheel_base_m: expected a number in [0.05, 2], got 'wide'"},
    {"list_for_mapping.yaml", 5, 10, "robot.start: expected a mapping, got a list"},
    {"quoted_number.yaml", 6, 12, "robot.mass_kg: expected a number in [0.1, 500], got the string '9.0'"},
    {"bool_expected.yaml", 8, 9, "route.loop: expected true or false, got 'sometimes'"},
    {"encoder_ticks_fractional.yaml", 5, 26, "robot.encoder_ticks_per_rev: expected an integer in [1, 1000000], got '500.5'"},
    {"objects_not_a_list.yaml", 4, 3, "objects: expected a list, got a mapping"},
    {"top_level_list.yaml", 1, 1, "scenario: expected a mapping, got a list"},
    // Out of range.
    {"negative_wheel_base.yaml", 5, 17, "robot.wheel_base_m: expected a number in [0.05, 2], got -0.33"},
    {"physics_step_too_big.yaml", 7, 19, "run.physics_step_s: expected a number in [0.0001, 0.1], got 0.5"},
    {"seed_negative.yaml", 6, 9, "run.seed: expected an integer in [0, 9000000000000000], got -7"},
    {"map_video_period_zero.yaml", 7, 50, "run.outputs.map_video_period_s: expected a number in [0.1, 3600], got 0"},
    {"slam_negative_ambiguity_margin.yaml", 7, 23, "slam.particle_filter.ambiguity_margin: expected a number in [0, 1000], got -1"},
    {"slam_negative_rival_margin.yaml", 6, 17, "slam.rival_margin: expected a number in [0, 1000], got -2"},
    {"slam_zero_independent_noise.yaml", 7, 25, "slam.independent_noise_db: expected a number in [0.1, 30], got 0"},
    {"slam_reinitialise_not_bool.yaml", 6, 31, "slam.reinitialisation.enabled: expected true or false, got 'yes please'"},
    {"route_localisation_unknown.yaml", 7, 3, "route.localisation: expected 'dead_reckoning' or 'slam', got 'gps'"},
    {"slam_negative_curvature_bias_sigma.yaml", 7, 32,
     "slam.odometry_bias.curvature_sigma_rad_per_m: expected a number in [0, 1], got -0.01"},
    {"slam_sensor_kind_unknown.yaml", 7, 5, "slam.sensor.kind: expected 'rssi', 'gaussian_range' or 'table', got 'uwb'"},
    {"slam_negative_range_scale_sigma.yaml", 7, 24,
     "slam.self_calibration.range_scale_sigma: expected a number in [0, 0.5], got -0.1"},
    {"radio_ranging_zero_sigma.yaml", 8, 14, "radio.ranging.sigma_m: expected a number in [0.001, 100], got 0"},
    {"radio_ranging_unknown_key.yaml", 6, 28, "radio.ranging: unknown key 'scal' (did you mean 'scale'?)"},
    {"radio_negative_device_gain_sigma.yaml", 6, 35, "radio.channel.device_gain_sigma_db: expected a number in [0, 20], got -3"},
    {"mote_id_zero.yaml", 4, 26, "objects[0].mote_id: expected an integer in [1, 65534], got 0"},
    {"mote_id_too_big.yaml", 6, 14, "objects[0].mote_id: expected an integer in [1, 65534], got 70000"},
    // Missing required keys: the location is the mapping that lacks the key.
    {"missing_world.yaml", 1, 1, "scenario: missing required key 'world'"},
    {"missing_robot.yaml", 1, 1, "scenario: missing required key 'robot'"},
    {"missing_robot_start.yaml", 4, 3, "robot: missing required key 'start'"},
    {"missing_world_bounds.yaml", 2, 3, "world: missing required key 'bounds'"},
    {"missing_object_name.yaml", 4, 5, "objects[0]: missing required key 'name'"},
    {"missing_object_texture.yaml", 4, 5, "objects[0]: missing required key 'texture' (or 'texture_file')"},
    {"missing_object_height.yaml", 4, 5, "objects[0]: missing required key 'height_m'"},
    // Unknown and duplicate keys.
    {"unknown_key_top_level.yaml", 5, 1, "scenario: unknown key 'rout' (did you mean 'route'?)"},
    {"unknown_key_nested.yaml", 7, 5,
     "robot.odometry_error: unknown key 'left_radius_scal' (did you mean 'left_radius_scale'?)"},
    {"unknown_key_in_list_item.yaml", 5, 34, "world.walls[1]: unknown key 'materail' (did you mean 'material'?)"},
    {"unknown_key_no_match.yaml", 7, 3,
     "run: unknown key 'colour'; expected one of: duration_s physics_step_s odometry_rate_hz controller_rate_hz seed "
     "outputs"},
    {"duplicate_key.yaml", 6, 3, "robot: duplicate key 'mass_kg'"},
    {"slam_renamed_key.yaml", 6, 3, "slam: unknown key 'particles' (it is now 'slam.particle_filter.particles')"},
    // Whole-scenario consistency.
    {"duplicate_mote_id.yaml", 5, 5, "objects[1].mote_id: 4 is already used by objects[0]"},
    {"slam_range_sensor_without_ranging_radio.yaml", 6, 3,
     "slam.sensor.kind: gaussian_range reads ranges, and the robot's radio measures none; set radio.ranging.enabled: true"},
    {"slam_table_sensor_without_table.yaml", 8, 3,
     "slam.sensor.kind: table reads its range sigma from a calibration table; give slam.calibration_file"},
    {"hello_names_collide.yaml", 8, 5, "objects[1].name: 'coffee_mug_kitchen_b' and 'coffee_mug_kitchen_a' begin with the same 16 bytes, the name a mote replies with"},
    {"duplicate_object_name.yaml", 5, 5, "objects[1].name: 'crate' is already used by objects[0]"},
    {"unknown_material.yaml", 4, 7, "world.walls[0].material: unknown material 'plasterboard'; define it under world.materials"},
    {"unknown_material_typo.yaml", 4, 7, "world.walls[0].material: unknown material 'drywal' (did you mean 'drywall'?)"},
    {"point_outside_bounds.yaml", 5, 7, "world.walls[1]: point (5, 9.5) is outside world.bounds"},
    {"robot_start_in_wall.yaml", 6, 10, "robot.start: (2.1, 1) overlaps world.walls[0]"},
    {"inverted_bounds.yaml", 3, 5, "world.bounds: expected max > min on both axes"},
    {"cruise_above_max_wheel_speed.yaml", 7, 3, "route.cruise_speed_mps: 0.800000 exceeds robot.max_wheel_speed_mps"},
    // Files and syntax.
    {"missing_texture_file.yaml", 4, 76, "objects[0].texture_file: file not found: 'no_such_texture.png'"},
    {"missing_ranging_sigma_table.yaml", 6, 28, "radio.ranging.sigma_table_file: file not found: 'no_such_table.csv'"},
    {"invalid_yaml.yaml", 3, 1, "invalid YAML: end of map flow not found"},
    {"empty.yaml", 1, 1, "scenario: the file is empty"},
    {"two_documents.yaml", 5, 1, "a second YAML document: a scenario file holds one (remove the '---' and what follows)"},
    {"start_just_outside_bounds.yaml", 3, 16, "robot.start: (10.00001, 1) is outside world.bounds (0, 0) .. (10, 10)"},
    // Contradictory or malformed shapes.
    {"texture_and_texture_file.yaml", 4, 88, "objects[0]: give either 'texture' (a built-in name) or 'texture_file', not both"},
    {"texture_variant_with_file.yaml", 4, 119,
     "objects[0].texture_variant: only a built-in 'texture' has variants (this one is a texture_file)"},
    {"texture_variant_out_of_range.yaml", 4, 117, "objects[0].texture_variant: expected an integer in [0, 1000], got 1001"},
    {"cylinder_with_size.yaml", 8, 5, "objects[0].size_m: a cylinder takes 'diameter_m', not 'size_m'"},
    {"box_with_diameter.yaml", 8, 5, "objects[0].diameter_m: only a cylinder has a diameter"},
    {"unknown_shape.yaml", 4, 38, "objects[0].shape: expected 'box' or 'cylinder', got 'sphere'"},
    {"frames_without_mission.yaml", 7, 12, "run.outputs.frames: the camera runs only during a mission"},
    {"unknown_event_category.yaml", 8, 23,
     "run.outputs.events: expected 'none', 'default', 'all', or categories: 'run', 'robot', 'discovery', 'slam', "
     "'radio', 'mission' or 'fault' (a list: their union), got 'radios' (did you mean 'radio'?)"},
    {"mission_target_typo.yaml", 8, 3, "mission.targets: 'mugg' is not the name of a smart object (did you mean 'mug'?)"},
    {"mission_bad_method.yaml", 10, 5, "mission.descriptors.method: expected 'mobif', 'sift', 'orb' or 'akaze', got 'surf'"},
    {"mission_negative_learned_detour.yaml", 6, 25, "mission.max_learned_detour_m: expected a number in [0, 1000], got -2"},
    {"object_descriptor_method_unknown.yaml", 6, 29, "objects[0].descriptor_method: expected 'mobif', 'sift', 'orb' or 'akaze', got 'surf'"},
    {"object_descriptor_method_on_dummy.yaml", 7, 5,
     "objects[0].descriptor_method: only a smart object (with a mote_id) carries descriptors"},
    {"polygon_two_points.yaml", 4, 16, "world.walls[0].polygon: expected at least 3 points, got 2"},
    {"theta_and_theta_deg.yaml", 4, 35, "robot.start.theta: give either 'theta' (radians) or 'theta_deg', not both"},
};

class MalformedScenario : public ::testing::TestWithParam<Expected> {};

TEST_P(MalformedScenario, IsRejectedAtTheDefect) {
  const Expected& e = GetParam();
  const std::string path = std::string(kDir) + e.file;
  try {
    load_scenario(path);
    FAIL() << path << " loaded, but it is malformed";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.where().file, path);
    EXPECT_EQ(error.where().line, e.line) << error.what();
    EXPECT_EQ(error.where().column, e.column) << error.what();
    EXPECT_NE(error.message().find(e.message), std::string::npos) << "message: " << error.message();
    // what() is what `smartobj validate` prints: "file:line:column: error: message".
    EXPECT_EQ(std::string(error.what()).rfind(path + ":" + std::to_string(e.line) + ":" + std::to_string(e.column) +
                                                  ": error: ",
                                              0),
              0u);
  }
}

std::string case_name(const ::testing::TestParamInfo<Expected>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllFiles, MalformedScenario, ::testing::ValuesIn(kCases), case_name);

// A file added to malformed/ without a row in the table would go untested.
TEST(MalformedScenarioTable, CoversEveryFile) {
  std::set<std::string> in_table;
  for (const Expected& e : kCases) EXPECT_TRUE(in_table.insert(e.file).second) << "twice in the table: " << e.file;
  std::set<std::string> on_disk;
  for (const auto& entry : std::filesystem::directory_iterator(kDir))
    if (entry.path().extension() == ".yaml") on_disk.insert(entry.path().filename().string());
  EXPECT_EQ(in_table, on_disk);
  EXPECT_GE(on_disk.size(), 24u);
}

TEST(MalformedScenarioTable, MissingScenarioFileNamesTheFile) {
  try {
    load_scenario("tests/sim/scenario/no_such_scenario.yaml");
    FAIL() << "a missing file loaded";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.where().line, 0);
    EXPECT_STREQ(error.what(), "tests/sim/scenario/no_such_scenario.yaml: error: scenario file not found");
  }
}

}  // namespace
}  // namespace smartobj::sim::scenario

namespace smartobj::sim::scenario {
namespace {

// Nesting 1000 deep, in flow and in block style: yaml-cpp gives up with "bad file"; the error must still
// name the file, the place and why.
TEST(MalformedScenarioText, NestingTooDeepSaysSoAtItsPlace) {
  std::string block = "name: deep\nworld:\n";
  for (int i = 1; i < 1000; ++i) block += std::string(2 * static_cast<std::size_t>(i), ' ') + "k" + std::to_string(i) + ":\n";
  const std::string flow = "name: deep\nworld: {a: " + std::string(1000, '[') + std::string(1000, ']') + "}\n";
  for (const std::string& text : {flow, block}) {
    try {
      load_scenario_from_string(text, "deep.yaml");
      FAIL() << "a 1000-deep file loaded";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.where().file, "deep.yaml");
      EXPECT_GE(e.where().line, 2);
      EXPECT_NE(e.message().find("invalid YAML: nested too deeply"), std::string::npos) << e.what();
      EXPECT_EQ(e.message().find("bad file"), std::string::npos) << e.what();
    }
  }
}

// A ',' outside brackets made yaml-cpp's LoadAll loop for ever (found by tests/fuzz/scenario_fuzz.cpp); it is an
// error at the comma, before or after a document, and a real second document is still reported as one.
TEST(MalformedScenarioText, AStrayCommaIsAnErrorAtTheComma) {
  const struct {
    const char* text;
    int line, column;
  } cases[] = {{",", 1, 1}, {", y", 1, 1}, {"# comment\n, y", 2, 1}, {"[1]\n,", 2, 1}};
  for (const auto& c : cases) {
    try {
      load_scenario_from_string(c.text, "comma.yaml");
      FAIL() << c.text << " loaded";
    } catch (const ScenarioError& e) {
      EXPECT_NE(e.message().find("invalid YAML: unexpected ',' outside a [ ] or { } collection"), std::string::npos)
          << c.text << ": " << e.what();
      EXPECT_EQ(e.where().line, c.line) << c.text;
      EXPECT_EQ(e.where().column, c.column) << c.text;
    }
  }
  try {
    load_scenario_from_string("world: {}\n---\nrobot: {}\n---\nx: 1\n", "three.yaml");
    FAIL() << "three documents loaded";
  } catch (const ScenarioError& e) {
    EXPECT_NE(e.message().find("a second YAML document"), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, 3);
  }
}

}  // namespace
}  // namespace smartobj::sim::scenario
