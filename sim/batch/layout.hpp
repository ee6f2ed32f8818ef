#pragma once
// The on-disk layout of a batch folder, the single source of truth for "what is done":
//   DIR/batch.json                    what the batch is (scenario, duration, seed base): refuses a mismatched resume
//   DIR/runs/<variant>/variant.json   the variant's settings and its position in the product
//   DIR/runs/<variant>/seed-<n>/      one run directory, written atomically by output::write_run
// A run is done iff its directory holds metrics.json. Hidden entries (".seed-3.partial-123") are the
// leftovers of interrupted writes: ignored, and removed by clean_stale().
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/batch/variant.hpp"

namespace smartobj::sim::batch {

namespace fs = std::filesystem;

// ".NAME.TAG-PID": a hidden temporary sibling, ignored by every reader and removed by clean_stale().
std::string hidden_name(const std::string& name, const std::string& tag);
fs::path runs_root(const fs::path& dir);
fs::path run_path(const fs::path& dir, const std::string& variant, std::uint64_t seed);
bool run_done(const fs::path& run_dir);
// Removes hidden temporary folders under DIR/runs; returns how many.
std::size_t clean_stale(const fs::path& dir);

// Writes `content` to `path` atomically (temporary sibling + rename).
void write_file_atomic(const fs::path& path, const std::string& content);
std::string read_file(const fs::path& path);  // throws std::runtime_error naming the file

void write_variant_info(const fs::path& dir, const Variant& v);
// Every variant folder that has a variant.json, sorted by (index, name).
std::vector<Variant> read_variants(const fs::path& dir);

struct FinishedRun {
  std::string variant;
  std::uint64_t seed = 0;
  fs::path path;
};
// Finished runs of a variant, sorted by seed (numerically), never in completion order.
std::vector<FinishedRun> finished_runs(const fs::path& dir, const std::string& variant);

// An exclusive advisory lock on DIR/.lock held for the object's lifetime (released by the kernel even on
// kill -9), so two batches never write the same folder at once.
class DirLock {
 public:
  explicit DirLock(const fs::path& dir);  // throws UsageError when another process holds it
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace smartobj::sim::batch
