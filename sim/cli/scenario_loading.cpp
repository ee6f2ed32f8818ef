#include "sim/cli/scenario_loading.hpp"

#include <glob.h>

#include <iostream>

#include "sim/batch/load_variant.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "sim/textures/texture_catalog.hpp"

namespace smartobj::sim::cli {

scenario::LoadConfig load_options() {
  scenario::LoadConfig options;
  options.known_textures = textures::builtin_texture_names();
  options.decodes_image = [](const std::string& path) {
    try {
      textures::load_texture_image(path);
      return true;
    } catch (const textures::TextureError&) {
      return false;
    }
  };
  return options;
}

std::optional<scenario::Scenario> load_or_report(const std::string& path) {
  try {
    return scenario::load_scenario(path, load_options());
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return std::nullopt;
  }
}

std::optional<scenario::Scenario> load_or_report(const std::string& path, const std::vector<batch::Setting>& settings,
                                                 const std::string& flag) {
  if (settings.empty()) return load_or_report(path);
  std::string given;
  for (const batch::Setting& s : settings) given += " " + flag + " " + s.key + "=" + s.value;
  try {
    return batch::load_variant(path, settings, load_options(), flag);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n  (with" << given << ")\n";
  } catch (const batch::UsageError& e) {
    std::cerr << path << ": error: " << e.what() << "\n";
  }
  return std::nullopt;
}

std::vector<std::string> expand_globs(const std::vector<std::string>& patterns) {
  std::vector<std::string> paths;
  for (const std::string& p : patterns) {
    if (p.find_first_of("*?[") == std::string::npos) {
      paths.push_back(p);
      continue;
    }
    glob_t g{};
    if (::glob(p.c_str(), 0, nullptr, &g) == 0)
      for (std::size_t i = 0; i < g.gl_pathc; ++i) paths.emplace_back(g.gl_pathv[i]);  // glob sorts its matches
    else
      paths.push_back(p);  // no match: let loading report the missing file by its name
    ::globfree(&g);
  }
  return paths;
}

}  // namespace smartobj::sim::cli
