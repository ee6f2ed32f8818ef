#include "sim/batch/plan.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "sim/batch/layout.hpp"

namespace smartobj::sim::batch {

namespace {
std::optional<std::size_t> parse_count(const std::string& s) {
  if (s.empty() || s.size() > 9) return std::nullopt;
  std::size_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  return v;
}

std::string hash_text(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}
}  // namespace

std::string exact_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto i = slash == std::string::npos ? std::nullopt : parse_count(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parse_count(text.substr(slash + 1));
  if (!i || !n || *n == 0 || *i >= *n)
    throw UsageError("--shard '" + text + "': expected I/N with 0 <= I < N (e.g. 3/16, or $SLURM_ARRAY_TASK_ID/16)");
  return {*i, *n};
}

std::vector<PlannedRun> plan_runs(const std::vector<Variant>& variants, std::size_t runs, std::uint64_t seed_base,
                                  Shard shard, const std::filesystem::path& out) {
  std::vector<PlannedRun> plan;
  const std::size_t nv = variants.size();
  for (std::size_t r = 0; r < runs; ++r)
    for (std::size_t v = 0; v < nv; ++v) {
      const std::size_t k = r * nv + v;
      if (k % shard.count != shard.index) continue;
      const std::uint64_t seed = seed_base + r;
      plan.push_back({k, v, seed, run_path(out, variants[v].name, seed)});
    }
  return plan;
}

void check_or_write_manifest(const std::filesystem::path& out, const std::string& scenario_path,
                             const std::string& scenario_text, std::optional<double> duration_s) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario_path;
  j["scenario_fnv1a"] = hash_text(scenario_text);
  j["duration_s"] = duration_s ? nlohmann::ordered_json(*duration_s) : nlohmann::ordered_json(nullptr);
  const std::filesystem::path file = out / "batch.json";
  if (std::filesystem::exists(file)) {
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(read_file(file));
    } catch (const std::exception& e) {
      throw UsageError(file.string() + ": not valid JSON (" + e.what() + ")");
    }
    if (old.value("scenario_fnv1a", "") != j["scenario_fnv1a"].get<std::string>())
      throw UsageError(out.string() + " holds runs of another scenario text (" + old.value("scenario", "?") +
                       "); use another --out");
    if (old["duration_s"] != nlohmann::json(j["duration_s"]))
      throw UsageError(out.string() + " holds runs with --duration " + old["duration_s"].dump() + ", not " +
                       j["duration_s"].dump() + "; use another --out");
    return;
  }
  write_file_atomic(file, j.dump(2) + "\n");
}

}  // namespace smartobj::sim::batch
