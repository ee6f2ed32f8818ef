#pragma once
// Loads a scenario the way every subcommand should: with the built-in texture catalogue, printing a
// compiler-style error and returning nullopt on failure.
#include <optional>
#include <string>
#include <vector>

#include "sim/batch/variant.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cli {

// The loader's settings every subcommand uses: the built-in texture names, and texture files decoded as the
// camera will decode them.
scenario::LoadConfig load_options();

std::optional<scenario::Scenario> load_or_report(const std::string& path);
// The same with settings applied to the file's YAML text first (mc's mechanism, batch/load_variant.hpp);
// `flag` names the option they came from in errors. A setting the scenario cannot take is reported like an
// invalid scenario.
std::optional<scenario::Scenario> load_or_report(const std::string& path, const std::vector<batch::Setting>& settings,
                                                 const std::string& flag);
// Expands shell-style globs ("scenarios/*.yaml") that the shell did not expand; keeps plain paths as given.
std::vector<std::string> expand_globs(const std::vector<std::string>& patterns);

}  // namespace smartobj::sim::cli
