#pragma once
// What loading a scenario text says: the full error line `smartobj validate` prints, or "" when it loads.
#include <string>

#include "sim/scenario/load_scenario.hpp"

namespace smartobj::test {

inline std::string load_error(const std::string& yaml, const sim::scenario::LoadConfig& options = {},
                              const std::string& file = "test.yaml") {
  try {
    sim::scenario::load_scenario_from_string(yaml, file, options);
  } catch (const sim::scenario::ScenarioError& e) {
    return e.what();
  }
  return "";
}

// A valid room (6 m x 5 m, one wall from (3, 0) to (3, 3), the robot at (1, 1)) with `extra` appended.
inline std::string room_with(const std::string& extra) {
  return "world:\n"
         "  bounds: {min: [0, 0], max: [6, 5]}\n"
         "  walls:\n"
         "    - {points: [[3, 0], [3, 3]], thickness_m: 0.2}\n"
         "robot:\n"
         "  start: {x: 1.0, y: 1.0}\n" +
         extra;
}

}  // namespace smartobj::test
