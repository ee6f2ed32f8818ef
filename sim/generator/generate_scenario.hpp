#pragma once
// The building generator: a GeneratorConfig -> a scenario file's text (the format of scenarios/README.md) with
// a walled building of rooms and doors, furniture, smart and dummy objects, a robot start and a mission that
// explores by itself (no route). A pure function of the config: the same config gives the same bytes.
#include <optional>
#include <stdexcept>
#include <string>

#include "sim/generator/building.hpp"
#include "sim/generator/generator_config.hpp"

namespace smartobj::sim::generator {

// The config asks for something out of range, or for more than fits in the building.
class GeneratorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What is wrong with the config ("rooms: expected an integer in [1, 16], got 20"), or nullopt.
std::optional<std::string> config_problem(const GeneratorConfig& config);

// The building, placed and checked (sim/generator/building_checks.hpp); a draw that fails a placement or a
// check is drawn again from the same stream. Throws GeneratorError when the config is invalid or no draw fits.
Building generate_building(const GeneratorConfig& config);

// The building as a scenario file, with a header saying how it was generated.
std::string generate_scenario(const GeneratorConfig& config);
// The same text for a building already generated from `config`.
std::string scenario_text(const Building& b, const GeneratorConfig& config);

// The command line that generates the same file ("smartobj generate --seed 7 --size 14x9 ...").
std::string generate_command(const GeneratorConfig& config);

}  // namespace smartobj::sim::generator
