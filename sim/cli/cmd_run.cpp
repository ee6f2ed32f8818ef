#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/option_checks.hpp"
#include "sim/cli/scenario_loading.hpp"
#include "sim/cli/version.hpp"
#include "sim/cosim/co_simulation.hpp"
#include "sim/output/run_headline.hpp"

namespace smartobj::sim::cli {

namespace {

struct RunArgs {
  std::vector<std::string> scenarios;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string out;
  std::vector<std::string> set;
  bool quiet = false;
  bool verbose = false;
};

// One scenario: --out is the run directory. Several: --out (default runs/) holds one folder per run.
std::string run_directory_for(const RunArgs& args, const scenario::Scenario& s, bool batch) {
  const std::string leaf = s.name + "-seed" + std::to_string(s.run.seed);
  if (!batch && !args.out.empty()) return args.out;
  return (std::filesystem::path(args.out.empty() ? "runs" : args.out) / leaf).string();
}

int run_one(const RunArgs& args, const std::vector<batch::Setting>& settings, const std::string& path, bool batch) {
  const auto loaded = load_or_report(path, settings, "--set");
  if (!loaded) return kExitScenario;
  try {
    // Slow set-up work (descriptor clouds built on a first run) is reported as it happens unless quiet.
    cosim::CoSimulation cosim(*loaded, {args.seed, args.duration_s, program_version(), args.quiet ? nullptr : &std::cerr});
    const std::string out = run_directory_for(args, cosim.scenario(), batch);
    // The simulator reports no progress while it runs: verbose says what starts, so a long batch shows where it is.
    if (args.verbose)
      std::cerr << path << ": running " << cosim.scenario().name << ", seed " << cosim.scenario().run.seed << ", "
                << cosim.scenario().run.duration_s << " s simulated\n";
    const output::RunRecord record = cosim.run();
    const auto write_start = std::chrono::steady_clock::now();
    output::write_run(record, out);
    const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count();
    if (!args.quiet)
      std::cout << path << ": " << output::run_headline(record, write_s) << "; outputs in "
                << std::filesystem::absolute(out).lexically_normal().string() << "\n";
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
  cmd->add_option("--seed", args->seed, "Master seed (overrides run.seed)")->check(seed_value());
  cmd->add_option("--duration", args->duration_s, "Simulated seconds (overrides run.duration_s)")
      ->check(number_in(scenario::kDurationRange));
  cmd->add_option("--out", args->out,
                  "Run directory (one scenario; default runs/NAME-seedN) or parent folder (several)");
  cmd->add_option("--set", args->set,
                  "KEY=VALUE: set a scenario key by its dotted path, as in the scenario file and mc --vary "
                  "(e.g. slam.sigma_db=5); repeatable")
      ->expected(1)
      ->allow_extra_args(false)  // one value per --set, so a SCENARIO after it is not taken as a value
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  CLI::Option* quiet = cmd->add_flag("--quiet,-q", args->quiet, "Print nothing but errors (on stderr)");
  cmd->add_flag("--verbose,-v", args->verbose, "Also say on stderr what each run is about to do")->excludes(quiet);
  cmd->callback([args, &result] {
    std::vector<batch::Setting> settings;
    for (const std::string& s : args->set) {
      const std::size_t eq = s.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::cerr << "run: error: --set '" << s << "': expected KEY=VALUE (e.g. slam.sigma_db=5)\n";
        result.exit_code = kExitUsage;
        return;
      }
      settings.push_back({s.substr(0, eq), s.substr(eq + 1)});
    }
    const std::vector<std::string> paths = expand_globs(args->scenarios);
    result.exit_code = kExitOk;
    for (const std::string& path : paths) {
      const int code = run_one(*args, settings, path, paths.size() > 1);
      if (code != kExitOk && result.exit_code == kExitOk) result.exit_code = code;
    }
  });
}

}  // namespace smartobj::sim::cli
