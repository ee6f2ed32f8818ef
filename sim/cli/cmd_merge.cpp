// smartobj merge: combines batch folders (e.g. the shards of a Slurm job array) and writes the summary.
#include <filesystem>
#include <iostream>
#include <memory>

#include "sim/batch/layout.hpp"
#include "sim/batch/merge.hpp"
#include "sim/batch/report.hpp"
#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"

namespace smartobj::sim::cli {

namespace {

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out;
};

int run_merge(const MergeArgs& a) {
  namespace fs = std::filesystem;
  using namespace smartobj::sim::batch;
  try {
    const fs::path out(a.out);
    DirLock lock(out);
    clean_stale(out);
    std::vector<fs::path> inputs(a.inputs.begin(), a.inputs.end());
    const MergeReport report = merge_dirs(inputs, out);
    std::cerr << "merge: " << report.copied << " run(s) copied, " << report.identical
              << " identical duplicate(s) skipped into " << out.string() << "\n";
    summarise_folder(out, std::cout, std::cerr);
    return kExitOk;
  } catch (const UsageError& e) {
    std::cerr << "merge: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const MergeInputError& e) {
    std::cerr << "merge: error: " << e.what() << "\n";
    return kExitScenario;
  } catch (const MergeConflict& e) {
    std::cerr << "merge: error: " << e.what() << "\n";
    return kExitScenario;
  } catch (const std::exception& e) {
    std::cerr << "merge: error: " << e.what() << "\n";
    return kExitRun;
  }
}

}  // namespace

void add_merge_command(CLI::App& app, CommandResult& result) {
  auto a = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand("merge", "Merge batch folders (shards) and write their summary");
  cmd->add_option("DIR", a->inputs, "Batch folders written by smartobj mc")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", a->out, "Merged batch folder")->required();
  cmd->callback([a, &result] { result.exit_code = run_merge(*a); });
}

}  // namespace smartobj::sim::cli
