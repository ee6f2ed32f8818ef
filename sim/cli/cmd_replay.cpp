#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/ranging/calibration_table.hpp"
#include "core/slam/mote_table.hpp"
#include "core/slam/replay_assumptions.hpp"
#include "core/slam/replay_meta.hpp"
#include "core/slam/replay_run.hpp"
#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/option_checks.hpp"
#include "core/io/run_directory.hpp"
#include "core/io/trajectory.hpp"
#include "sim/output/trajectory_errors_json.hpp"

namespace smartobj::sim::cli {

namespace {

struct ReplayArgs {
  std::string log;
  std::string out;
  std::optional<std::uint64_t> seed;
};

nlohmann::ordered_json mote_metrics(const core::slam::ReplayLog& log, const core::slam::ReplayResult& r) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& m : r.motes) {
    nlohmann::ordered_json j;
    j["id"] = m.id;
    const auto truth = log.truth_motes.find(m.id);
    j["true_xy"] = truth == log.truth_motes.end() ? nlohmann::ordered_json(nullptr)
                                                  : nlohmann::ordered_json::array({truth->second.x, truth->second.y});
    j["est_xy"] = m.initialised ? nlohmann::ordered_json::array({m.mean.x(), m.mean.y()}) : nlohmann::ordered_json(nullptr);
    j["error_m"] = m.initialised && truth != log.truth_motes.end()
                       ? nlohmann::ordered_json(std::hypot(m.mean.x() - truth->second.x, m.mean.y() - truth->second.y))
                       : nullptr;
    j["init_time_s"] = m.init_time ? nlohmann::ordered_json(m.init_time->seconds()) : nullptr;
    j["observations"] = m.observations;
    list.push_back(std::move(j));
  }
  return list;
}

int run_replay_command(const ReplayArgs& args) {
  core::slam::ReplayLog log;
  core::slam::RangeOnlySlamConfig config;
  std::uint64_t seed = 1;
  core::slam::ReplayAssumptions assumed;
  try {
    log = core::slam::read_replay_log_file(args.log);
    if (const auto given = core::slam::apply_replay_meta(log, config)) seed = *given;
    assumed = core::slam::complete_replay_config(log, config);
  } catch (const core::slam::ReplayLogError& e) {
    // Its message starts with "<file>:<line>: ", as a scenario error's location does.
    std::cerr << "error: " << e.what() << "\n";
    return kExitScenario;
  } catch (const core::ranging::CalibrationError& e) {
    std::cerr << args.log << ": error: " << e.what() << "\n";
    return kExitScenario;
  }
  if (args.seed) seed = *args.seed;
  for (const std::string& line : core::slam::describe_assumptions(assumed, config)) {
    if (line.starts_with("warning: ")) std::cerr << args.log << ": " << line << "\n";
    else std::cout << args.log << ": " << line << "\n";
  }
  try {
    const core::slam::ReplayResult result = core::slam::run_replay(log, config, seed);
    core::io::RunDirectory dir(args.out);
    dir.write_text("motes.csv", core::slam::motes_csv(result.motes));
    core::io::Trajectory path;
    for (const auto& p : result.trajectory) path.push_back({p.time, p.pose});
    dir.write_text("slam.tum", core::io::to_tum(path));
    nlohmann::ordered_json m;
    m["log"] = std::filesystem::path(args.log).filename().string();
    m["seed"] = seed;
    m["events"] = log.events.size();
    m["bounds_m"] = {config.bounds.min_x, config.bounds.min_y, config.bounds.max_x, config.bounds.max_y};
    m["bounds_inferred"] = assumed.bounds_inferred;
    m["motes"] = mote_metrics(log, result);
    if (!log.truth_poses.empty()) {
      const auto& t = log.truth_poses.back().pose;
      m["robot_final_error_m"] = std::hypot(result.final_pose.x - t.x, result.final_pose.y - t.y);
      core::io::Trajectory truth;
      for (const auto& p : log.truth_poses) truth.push_back({p.time, p.pose});
      m["trajectory_errors"] = {{"slam", output::trajectory_errors_json(path, truth)}};
    }
    dir.write_text("metrics.json", m.dump(2) + "\n");
    dir.commit();
    std::cout << args.log << ": replayed " << log.events.size() << " events, " << result.motes.size()
              << " motes; outputs in " << std::filesystem::absolute(args.out).lexically_normal().string() << "\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << args.log << ": error: " << e.what() << "\n";
    return kExitRun;
  }
}

}  // namespace

void add_replay_command(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand("replay", "Run range-only SLAM on a logged dataset (core/slam/REPLAY_FORMAT.md)");
  cmd->add_option("LOG", args->log, "Replay log (CSV), e.g. replay.csv of a run directory")->required();
  cmd->add_option("--out", args->out, "Output directory")->required();
  cmd->add_option("--seed", args->seed, "Seed of the filter's random stream (default: the log's meta seed)")
      ->check(seed_value());
  cmd->callback([args, &result] { result.exit_code = run_replay_command(*args); });
}

}  // namespace smartobj::sim::cli
