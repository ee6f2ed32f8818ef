#pragma once
// A scenario file with a variant's settings applied to its YAML text, loaded and validated as usual.
#include <string>
#include <vector>

#include "sim/batch/variant.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace smartobj::sim::batch {

// Throws scenario::ScenarioError for a bad scenario (file:line:column of the original file when the
// settings only replaced values), UsageError for a setting the scenario cannot take; `flag` names the option
// the settings came from in those messages.
scenario::Scenario load_variant(const std::string& path, const std::vector<Setting>& settings,
                                const scenario::LoadConfig& options, const std::string& flag = "--vary");

}  // namespace smartobj::sim::batch
