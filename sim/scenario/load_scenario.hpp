#pragma once
// load_scenario: YAML file -> validated Scenario, or a ScenarioError naming file:line:column.
#include <functional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"
#include "sim/scenario/scenario_error.hpp"

namespace smartobj::sim::scenario {

struct LoadConfig {
  // Names a texture may take besides a texture_file; empty = any name is accepted.
  std::vector<std::string> known_textures;
  // Whether an image file given as texture_file decodes (the camera's own reader); unset = only that it exists.
  std::function<bool(const std::string& path)> decodes_image;
};

Scenario load_scenario(const std::string& path, const LoadConfig& options = {});
// The same from text already in memory (tests); `file` is the name used in messages and for
// resolving relative texture files.
Scenario load_scenario_from_string(const std::string& yaml, const std::string& file, const LoadConfig& options = {});

}  // namespace smartobj::sim::scenario
