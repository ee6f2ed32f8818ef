#pragma once
// runs.csv: one row per finished run of a batch (variant, seed, then every scalar metric of its metrics.json
// under its dotted key, as collect.hpp flattens it), for analyses the summary does not make. The columns are
// the union over the runs in the order they first appear (variants by index, runs by seed, keys as collect()
// flattens them), so the same runs give the same file whatever the number of workers or shards; a run without
// a metric has an empty cell, as has a null.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/batch/collect.hpp"

namespace smartobj::sim::batch {

std::string runs_csv(const std::vector<VariantData>& data);
// Writes DIR/runs.csv atomically.
void write_runs_table(const std::filesystem::path& dir, const std::vector<VariantData>& data);

}  // namespace smartobj::sim::batch
