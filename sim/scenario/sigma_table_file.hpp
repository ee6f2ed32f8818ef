#pragma once
// A `distance_m,sigma_m` table named by a scenario key (the filter's calibration table, the ranging radio's
// noise): found relative to the scenario's folder, read once so that a bad row is an error at the key, and
// kept as an absolute path, so that the resolved scenario names the same file from any folder.
#include <filesystem>
#include <string>

#include "sim/scenario/map_reader.hpp"

namespace smartobj::sim::scenario {

// Does nothing for an empty name (the resolved scenario's way of writing "no file").
void resolve_sigma_table_file(const MapReader& map, const std::string& key, const std::filesystem::path& base_dir,
                              std::string& file);

}  // namespace smartobj::sim::scenario
