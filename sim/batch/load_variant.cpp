#include "sim/batch/load_variant.hpp"

#include <fstream>
#include <sstream>


namespace smartobj::sim::batch {

scenario::Scenario load_variant(const std::string& path, const std::vector<Setting>& settings,
                                const scenario::LoadConfig& options, const std::string& flag) {
  if (settings.empty()) return scenario::load_scenario(path, options);
  std::ifstream in(path, std::ios::binary);
  if (!in) return scenario::load_scenario(path, options);  // let the loader word the missing-file error
  std::ostringstream text;
  text << in.rdbuf();
  const EditedScenario edited = apply_settings(text.str(), settings, path, flag);
  try {
    return scenario::load_scenario_from_string(edited.yaml, path, options);
  } catch (const scenario::ScenarioError& e) {
    if (!edited.added_keys.empty()) {
      std::string keys;
      for (const std::string& k : edited.added_keys) keys += (keys.empty() ? "" : ", ") + k;
      throw UsageError(flag + " " + keys + ": not accepted by " + path + " once added: " + e.message() +
                       " (line:column of the document rewritten by " + flag + ")");
    }
    if (!edited.lines_preserved)
      throw scenario::ScenarioError(e.where(), e.message() + " (line:column of the document rewritten by " + flag + ")");
    throw;
  }
}

}  // namespace smartobj::sim::batch
