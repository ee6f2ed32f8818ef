// libFuzzer target: any text as a scenario file, through everything `smartobj validate` does (YAML parse,
// base: and generator: expansion, every section's parser, the consistency, geometry and fault checks).
// Properties checked (abort = finding): the loader returns a Scenario or throws a ScenarioError, nothing else
// escapes; a loaded scenario's resolved YAML (what a run directory keeps) loads again and resolves to the same
// text, so the file a run writes reproduces the run.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/scenario/load_scenario.hpp"
#include "sim/scenario/write_scenario.hpp"
#include "sim/textures/texture_catalog.hpp"

namespace scenario = smartobj::sim::scenario;

namespace {

const scenario::LoadConfig& options() {
  static const scenario::LoadConfig config = [] {
    scenario::LoadConfig c;
    c.known_textures = smartobj::sim::textures::builtin_texture_names();
    return c;
  }();
  return config;
}

// The name the text is loaded under: in scenarios/faults/, so a seed's `base: ../office.yaml` resolves.
constexpr const char* kFile = SMARTOBJ_FUZZ_SCENARIO_FILE;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  scenario::Scenario s;
  try {
    s = scenario::load_scenario_from_string(text, kFile, options());
  } catch (const scenario::ScenarioError&) {
    return 0;
  }
  const scenario::WriteInfo info{"fuzz", s.run.seed};
  const std::string resolved = scenario::write_scenario_yaml(s, info);
  try {
    const std::string again = scenario::write_scenario_yaml(scenario::load_scenario_from_string(resolved, kFile, options()), info);
    if (again != resolved) {
      std::fprintf(stderr, "resolved scenario does not reproduce itself:\n%s\n---- reloaded:\n%s\n", resolved.c_str(),
                   again.c_str());
      std::abort();
    }
  } catch (const scenario::ScenarioError& e) {
    std::fprintf(stderr, "resolved scenario does not load: %s\n%s\n", e.what(), resolved.c_str());
    std::abort();
  }
  return 0;
}
