#include <filesystem>
#include <iostream>
#include <memory>

#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/scenario_loading.hpp"
#include "sim/cli/version.hpp"
#include "sim/cosim/co_simulation.hpp"

namespace smartobj::sim::cli {

namespace {

struct RunArgs {
  std::vector<std::string> scenarios;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string out;
};

// One scenario: --out is the run directory. Several: --out (default runs/) holds one folder per run.
std::string run_directory_for(const RunArgs& args, const scenario::Scenario& s, bool batch) {
  const std::string leaf = s.name + "-seed" + std::to_string(s.run.seed);
  if (!batch && !args.out.empty()) return args.out;
  return (std::filesystem::path(args.out.empty() ? "runs" : args.out) / leaf).string();
}

int run_one(const RunArgs& args, const std::string& path, bool batch) {
  const auto loaded = load_or_report(path);
  if (!loaded) return kExitScenario;
  try {
    cosim::CoSimulation cosim(*loaded, {args.seed, args.duration_s, program_version()});
    const output::RunRecord record = cosim.run();
    const std::string out = run_directory_for(args, cosim.scenario(), batch);
    output::write_run(record, out);
    std::cout << path << ": simulated " << record.metrics.value("sim_time_s", 0.0) << " s in " << record.wall_time_s
              << " s wall; outputs in " << std::filesystem::absolute(out).lexically_normal().string() << "\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << path << ": error: " << e.what() << "\n";
    return kExitRun;
  }
}

}  // namespace

void add_run_command(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run scenario(s) and write a run directory for each");
  cmd->add_option("SCENARIO", args->scenarios, "Scenario file(s) (YAML); globs allowed")->required();
  cmd->add_option("--seed", args->seed, "Master seed (overrides run.seed)");
  cmd->add_option("--duration", args->duration_s, "Simulated seconds (overrides run.duration_s)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", args->out,
                  "Run directory (one scenario; default runs/NAME-seedN) or parent folder (several)");
  cmd->callback([args, &result] {
    const std::vector<std::string> paths = expand_globs(args->scenarios);
    result.exit_code = kExitOk;
    for (const std::string& path : paths) {
      const int code = run_one(*args, path, paths.size() > 1);
      if (code != kExitOk && result.exit_code == kExitOk) result.exit_code = code;
    }
  });
}

}  // namespace smartobj::sim::cli
