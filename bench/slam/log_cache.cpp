#include "bench/slam/log_cache.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace smartobj::bench::slam {

core::slam::ReplayLog cached_or_generated(const SlamDataSource& source, std::uint64_t seed, double sigma_db,
                                          const std::string& dir, LogContent content) {
  namespace fs = std::filesystem;
  char name[160];
  std::snprintf(name, sizeof name, "%s_%gdb_seed%llu.csv", source.name().c_str(), sigma_db,
                static_cast<unsigned long long>(seed));
  const fs::path path = fs::path(dir) / name;
  if (fs::exists(path)) {
    core::slam::ReplayLog log = core::slam::read_replay_log_file(path.string());
    if (content == LogContent::kRadioOnly) keep_radio_only(log);
    if (log.truth_poses.empty()) throw core::slam::ReplayLogError(path.string() + ":0: no truth_pose row, nothing to score");
    return log;
  }
  const core::slam::ReplayLog log = source.generate(seed, sigma_db);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::slam::ReplayLogError(dir + ":0: cannot create the log directory: " + ec.message());
  const fs::path partial = path.string() + ".partial";
  core::slam::write_replay_log_file(partial.string(), log);
  fs::rename(partial, path, ec);
  if (ec) throw core::slam::ReplayLogError(path.string() + ":0: cannot rename the written log: " + ec.message());
  return log;
}

}  // namespace smartobj::bench::slam
