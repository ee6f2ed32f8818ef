// An unknown or misspelled key is named with the key it most likely meant, or with the full list of the keys
// its mapping takes, whichever sections the file happens to give.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/write_scenario.hpp"
#include "tests/support/load_error.hpp"

namespace smartobj::sim::scenario {
namespace {

using test::load_error;
using test::room_with;

const char* const kObject = "  - {name: a, pose: {x: 2, y: 4}, size_m: [0.2, 0.2], height_m: 0.3, ";

TEST(UnknownKeys, AMisspelledSectionAbsentFromTheFileIsStillSuggested) {
  EXPECT_EQ(load_error(room_with("misson: {}\n")), "test.yaml:7:1: error: scenario: unknown key 'misson' (did you mean 'mission'?)");
  EXPECT_EQ(load_error(room_with("zzzz: 1\n")),
            "test.yaml:7:1: error: scenario: unknown key 'zzzz'; expected one of: name generator base world objects "
            "robot route run radio discovery slam camera mission faults");
}

TEST(UnknownKeys, AMisspelledAlternativeOfARequiredKeyIsTheUnknownKey) {
  EXPECT_EQ(load_error(room_with("objects:\n" + std::string(kObject) + "texure_file: x.png}\n")),
            "test.yaml:8:70: error: objects[0]: unknown key 'texure_file' (did you mean 'texture_file'?); 'texture' or "
            "'texture_file' is required");
  EXPECT_EQ(load_error(room_with("objects:\n" + std::string(kObject) + "colour: red}\n")),
            "test.yaml:8:5: error: objects[0]: missing required key 'texture' (or 'texture_file')");
}

TEST(UnknownKeys, AnOptionalKeyReadOnlyWhenGivenIsStillSuggested) {
  EXPECT_EQ(load_error(room_with("objects:\n" + std::string(kObject) + "texture: metal, descriptor_methd: orb}\n")),
            "test.yaml:8:86: error: objects[0]: unknown key 'descriptor_methd' (did you mean 'descriptor_method'?)");
}

TEST(UnknownKeys, AnUnknownTextureNameListsTheKnownOnes) {
  LoadConfig options;
  options.known_textures = {"metal", "wood"};
  EXPECT_EQ(load_error(room_with("objects:\n" + std::string(kObject) + "texture: marble}\n"), options),
            "test.yaml:8:70: error: objects[0].texture: unknown built-in texture 'marble'; expected one of: metal wood");
  EXPECT_EQ(load_error(room_with("objects:\n" + std::string(kObject) + "texture: metel}\n"), options),
            "test.yaml:8:70: error: objects[0].texture: unknown built-in texture 'metel' (did you mean 'metal'?)");
}

// The keys an unknown key is compared with, from "...; expected one of: a b c".
std::set<std::string> listed_keys(const std::string& error) {
  const std::string marker = "expected one of:";
  const auto at = error.find(marker);
  std::set<std::string> keys;
  if (at == std::string::npos) return keys;
  std::istringstream words(error.substr(at + marker.size()));
  for (std::string w; words >> w;) keys.insert(w);
  return keys;
}

// Every mapping of a fully written scenario (every key its reader takes, defaults included): an unknown key put
// into it is answered with a list that holds every key the mapping has.
TEST(UnknownKeys, EveryMappingListsEveryKeyItTakes) {
  const std::string full = write_scenario_yaml(load_scenario("scenarios/office.yaml"), {"test", 1});
  std::size_t mappings = 0;
  // A path is a list of steps: a key, or "#i" for the i-th item of a list.
  std::function<void(const YAML::Node&, std::vector<std::string>)> walk = [&](const YAML::Node& node,
                                                                               std::vector<std::string> path) {
    if (node.IsSequence())
      for (std::size_t i = 0; i < node.size(); ++i) {
        auto inner = path;
        inner.push_back("#" + std::to_string(i));
        walk(node[i], inner);
      }
    if (!node.IsMap()) return;
    std::set<std::string> keys;
    for (const auto& kv : node) keys.insert(kv.first.Scalar());
    // world.materials' keys are names, not keys of a schema.
    const bool names = !path.empty() && path.back() == "materials";
    if (!names) {
      YAML::Node doc = YAML::Load(full);
      YAML::Node target = doc;
      for (const std::string& step : path)
        target.reset(step[0] == '#' ? target[std::stoul(step.substr(1))] : target[step]);
      target["zzzz_unknown"] = 1;
      std::ostringstream text;
      text << doc;
      const std::string error = load_error(text.str());
      const std::set<std::string> listed = listed_keys(error);
      for (const std::string& k : keys) EXPECT_TRUE(listed.count(k)) << "'" << k << "' not listed in: " << error;
      ++mappings;
    }
    for (const auto& kv : node) {
      auto inner = path;
      inner.push_back(kv.first.Scalar());
      walk(kv.second, inner);
    }
  };
  walk(YAML::Load(full), {});
  EXPECT_GT(mappings, 50u);
}

}  // namespace
}  // namespace smartobj::sim::scenario
