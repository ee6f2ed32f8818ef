#pragma once
// Which runs a batch (or one shard of it) consists of. Run k enumerates (seed index, variant) with the
// variant fastest: k = r * V + v, seed = seed_base + r; shard I/N takes the runs with k mod N == I. The
// plan depends only on the arguments, so shards of a Slurm array partition the batch exactly.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/batch/variant.hpp"

namespace smartobj::sim::batch {

struct Shard {
  std::size_t index = 0, count = 1;
};
Shard parse_shard(const std::string& text);  // "I/N", 0 <= I < N; throws UsageError

struct PlannedRun {
  std::size_t k = 0;
  std::size_t variant = 0;  // index into the variants
  std::uint64_t seed = 0;
  std::filesystem::path dir;
};
std::vector<PlannedRun> plan_runs(const std::vector<Variant>& variants, std::size_t runs, std::uint64_t seed_base,
                                  Shard shard, const std::filesystem::path& out);

// DIR/batch.json records the scenario text's hash and the duration; a later mc into the same DIR with a
// different scenario or duration would mix incomparable runs, so it is refused (UsageError).
void check_or_write_manifest(const std::filesystem::path& out, const std::string& scenario_path,
                             const std::string& scenario_text, std::optional<double> duration_s);

// "%.17g": a double as text that reads back to the same value (for worker arguments).
std::string exact_number(double v);

}  // namespace smartobj::sim::batch
