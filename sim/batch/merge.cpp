#include "sim/batch/merge.hpp"

#include <unistd.h>

#include <map>
#include <nlohmann/json.hpp>

#include "sim/batch/layout.hpp"

namespace smartobj::sim::batch {

namespace {

struct Source {
  Variant variant;
  FinishedRun run;
};

// A JSON object from `file`, or a MergeInputError naming the file and what is wrong with it.
nlohmann::json read_json_object(const fs::path& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file));
  } catch (const nlohmann::json::exception& e) {
    throw MergeInputError(file.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw MergeInputError(file.string() + ": expected a JSON object, got " + j.type_name());
  return j;
}

// The batch identity a batch.json holds: its scenario text's hash and duration (see plan.hpp).
std::string batch_identity(const fs::path& file) {
  const nlohmann::json j = read_json_object(file);
  const auto hash = j.find("scenario_fnv1a");
  if (hash == j.end() || !hash->is_string())
    throw MergeInputError(file.string() + ": expected a string 'scenario_fnv1a', the hash of the batch's scenario");
  const auto duration = j.find("duration_s");
  return hash->get<std::string>() + " " + (duration == j.end() ? nlohmann::json() : *duration).dump();
}

bool same_settings(const Variant& a, const Variant& b) {
  if (a.settings.size() != b.settings.size()) return false;
  for (std::size_t i = 0; i < a.settings.size(); ++i)
    if (a.settings[i].key != b.settings[i].key || a.settings[i].value != b.settings[i].value) return false;
  return true;
}

}  // namespace

MergeReport merge_dirs(const std::vector<fs::path>& inputs, const fs::path& out) {
  // Pass 1: gather and check everything (every manifest and every metrics.json the summary will read), so a
  // conflict or a damaged input leaves `out` untouched.
  std::map<std::string, Variant> variants;
  std::map<std::pair<std::string, std::uint64_t>, fs::path> chosen;  // run -> the copy to use
  std::vector<Source> to_copy;
  MergeReport report;
  std::vector<fs::path> all = {out};
  all.insert(all.end(), inputs.begin(), inputs.end());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const fs::path& dir = all[i];
    std::error_code ec;
    if (i > 0 && !fs::is_directory(runs_root(dir), ec))
      throw MergeInputError(dir.string() + ": not a batch folder (no runs/ inside)");
    std::vector<Variant> found;
    try {
      found = read_variants(dir);
    } catch (const std::runtime_error& e) {
      throw MergeInputError(e.what());  // names the variant.json
    }
    for (const Variant& v : found) {
      const auto [it, fresh] = variants.emplace(v.name, v);
      if (!fresh && !same_settings(it->second, v))
        throw MergeConflict("variant " + v.name + " has different settings in " + dir.string());
      for (const FinishedRun& r : finished_runs(dir, v.name)) {
        read_json_object(r.path / "metrics.json");
        const auto key = std::pair{v.name, r.seed};
        const auto [c, first] = chosen.emplace(key, r.path);
        if (first) {
          if (i > 0) to_copy.push_back({v, r});
          continue;
        }
        if (fs::equivalent(c->second, r.path, ec)) continue;
        if (read_file(c->second / "metrics.json") != read_file(r.path / "metrics.json"))
          throw MergeConflict("conflicting duplicates of " + v.name + "/seed-" + std::to_string(r.seed) + ": " +
                              c->second.string() + " and " + r.path.string() + " have different metrics.json");
        ++report.identical;
      }
    }
  }
  // The batches must be of the same scenario text and duration (see plan.hpp); the first manifest is kept.
  std::string manifest;
  fs::path manifest_from;
  for (const fs::path& dir : all) {
    if (!fs::exists(dir / "batch.json")) continue;
    const std::string identity = batch_identity(dir / "batch.json");
    if (manifest.empty()) {
      manifest = identity;
      manifest_from = dir;
    } else if (identity != manifest) {
      throw MergeConflict(dir.string() + " and " + manifest_from.string() +
                          " are batches of different scenario texts or durations (batch.json)");
    }
  }
  if (!manifest_from.empty() && !fs::exists(out / "batch.json"))
    write_file_atomic(out / "batch.json", read_file(manifest_from / "batch.json"));
  // Pass 2: copy, each run through a hidden temporary folder renamed into place.
  for (const auto& [name, v] : variants)
    if (!fs::exists(runs_root(out) / name / "variant.json")) write_variant_info(out, v);
  for (const Source& s : to_copy) {
    const fs::path target = run_path(out, s.variant.name, s.run.seed);
    const fs::path temp = target.parent_path() / hidden_name(target.filename().string(), "merge");
    fs::remove_all(temp);
    fs::remove_all(target);  // an unfinished folder (no metrics.json) of the same name
    fs::copy(s.run.path, temp, fs::copy_options::recursive);
    fs::rename(temp, target);
    ++report.copied;
  }
  return report;
}

}  // namespace smartobj::sim::batch
