#pragma once
// One run of a batch, as the worker process does it: the variant loaded (load_variant.hpp), run, and
// written atomically. Its own target (sim_batch_run) so that summaries and merges need no simulator.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/batch/load_variant.hpp"

namespace smartobj::sim::batch {

struct SingleRun {
  std::string scenario_path;
  std::vector<Setting> settings;
  std::uint64_t seed = 0;
  std::optional<double> duration_s;
  std::string out_dir;
  std::string program_version;
};
void run_single(const SingleRun& run, const scenario::LoadConfig& options);

}  // namespace smartobj::sim::batch
