#pragma once
// Merges batch folders (shards run separately, e.g. by a Slurm job array) into one: every finished run
// directory is copied atomically; a run present in several inputs must be byte-identical in its
// metrics.json, otherwise nothing is copied and a MergeConflict names both copies. Every input's files are
// checked before anything is copied: a damaged one is a MergeInputError naming it, and `out` is left as it was.
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace smartobj::sim::batch {

class MergeConflict : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A batch folder's file (batch.json, variant.json, metrics.json) that cannot be read as what it should be; the
// message names the file.
class MergeInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MergeReport {
  std::size_t copied = 0, identical = 0;
};

MergeReport merge_dirs(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out);

}  // namespace smartobj::sim::batch
