#pragma once
// write_scenario_yaml: a loaded Scenario -> the YAML text of the scenario as it was resolved (every
// field written, defaults included, angles in radians), so a run directory says exactly what ran.
// The output is itself a valid scenario: load_scenario() of it gives back an equal Scenario.
#include <cstdint>
#include <string>

#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::scenario {

struct WriteInfo {
  std::string program_version;  // e.g. "smartobj 0.1.0"
  std::uint64_t seed = 1;       // the seed the run used (a --seed flag may override run.seed)
};

// Deterministic byte for byte: fixed key order, materials sorted by name, doubles in the shortest form
// that reads back to the same value. Provenance (version, seed) goes in a leading comment so no extra
// key is needed; run.seed is written as info.seed, so running the file again reproduces the run.
std::string write_scenario_yaml(const Scenario& scenario, const WriteInfo& info);

}  // namespace smartobj::sim::scenario
