#pragma once
// The last step of `mc` and `merge` alike: read every finished run of a batch folder, write summary.md,
// summary.csv, runs.csv and the plots at its top, and print the console summary.
#include <filesystem>
#include <ostream>

namespace smartobj::sim::batch {

void summarise_folder(const std::filesystem::path& dir, std::ostream& out, std::ostream& warnings);

}  // namespace smartobj::sim::batch
