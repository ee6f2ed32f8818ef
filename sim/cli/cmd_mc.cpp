// smartobj mc: Monte Carlo batches (see sim/batch). Every run is a worker process, the hidden
// subcommand `mc-worker` of this same binary: a run that crashes is reported and the batch goes on.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/common/quoted_value.hpp"
#include "sim/batch/layout.hpp"
#include "sim/batch/plan.hpp"
#include "sim/batch/process_pool.hpp"
#include "sim/batch/progress.hpp"
#include "sim/batch/report.hpp"
#include "sim/batch/run_single.hpp"
#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/option_checks.hpp"
#include "sim/cli/scenario_loading.hpp"
#include "sim/cli/version.hpp"

namespace smartobj::sim::cli {

namespace {

namespace fs = std::filesystem;
using namespace smartobj::sim::batch;

// A batch folder holds one run folder per run; beyond these the plan alone would not fit in memory.
constexpr double kMaxRunsPerVariant = 1e6;
constexpr double kMaxRunsPerBatch = 1e7;

struct McArgs {
  std::string scenario;
  std::size_t runs = 10;
  int jobs = 1;
  std::string out;
  std::optional<double> duration_s;
  std::vector<std::string> vary;
  std::string shard = "0/1";
  std::uint64_t seed_base = 1;
};

struct WorkerArgs {
  std::string scenario, out;
  std::uint64_t seed = 0;
  std::optional<double> duration_s;
  std::vector<std::string> set;
};

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Logs are kept for failed runs only; the folders of the others go.
void remove_empty_log_folders(const fs::path& logs) {
  std::error_code ec;
  if (!fs::is_directory(logs, ec)) return;
  for (const auto& e : fs::directory_iterator(logs, ec))
    if (e.is_directory() && fs::is_empty(e.path(), ec)) fs::remove(e.path(), ec);
  if (fs::is_empty(logs, ec)) fs::remove(logs, ec);
}

std::vector<std::string> worker_argv(const std::string& exe, const McArgs& a, const Variant& v, const PlannedRun& r) {
  std::vector<std::string> argv = {exe, "mc-worker", a.scenario, "--seed", std::to_string(r.seed), "--out", r.dir.string()};
  if (a.duration_s) {
    argv.push_back("--duration");
    argv.push_back(exact_number(*a.duration_s));
  }
  for (const Setting& s : v.settings) {
    argv.push_back("--set");
    argv.push_back(s.key + "=" + s.value);
  }
  return argv;
}

int run_mc(const McArgs& a) {
  const Shard shard = parse_shard(a.shard);
  std::vector<VarySpec> specs;
  for (const std::string& v : a.vary) specs.push_back(parse_vary(v));
  const std::vector<Variant> variants = expand_variants(specs);
  // Sizes a batch folder cannot hold, refused before anything is planned or loaded.
  if (static_cast<double>(variants.size()) * static_cast<double>(a.runs) > kMaxRunsPerBatch) {
    std::cerr << "mc: error: " << variants.size() << " variant(s) x " << a.runs << " runs is more than "
              << static_cast<long long>(kMaxRunsPerBatch) << " runs in one batch; give fewer seeds or variants\n";
    return kExitUsage;
  }
  if (static_cast<double>(a.seed_base) + static_cast<double>(a.runs) - 1 > scenario::kSeedRange.max) {
    std::cerr << "mc: error: --seed-base " << a.seed_base << " + " << a.runs << " runs goes past the largest seed, "
              << static_cast<long long>(scenario::kSeedRange.max) << "\n";
    return kExitUsage;
  }
  // Validate every variant before anything runs: errors name file:line:column (or the --vary key).
  const scenario::LoadConfig options = load_options();
  std::string scenario_name;
  for (const Variant& v : variants) {
    try {
      scenario_name = load_variant(a.scenario, v.settings, options).name;
    } catch (const scenario::ScenarioError& e) {
      std::cerr << e.what() << "\n";
      if (!v.settings.empty()) std::cerr << "  (in variant " << v.name << ")\n";
      return kExitScenario;
    }
  }
  const fs::path out = a.out.empty() ? fs::path("runs") / ("mc-" + scenario_name) : fs::path(a.out);
  DirLock lock(out);
  check_or_write_manifest(out, a.scenario, read_all(a.scenario), a.duration_s);
  if (const std::size_t stale = clean_stale(out)) std::cerr << "mc: removed " << stale << " unfinished run folder(s)\n";
  for (const Variant& v : variants) write_variant_info(out, v);

  const std::vector<PlannedRun> plan = plan_runs(variants, a.runs, a.seed_base, shard, out);
  std::vector<PlannedRun> todo;
  for (const PlannedRun& r : plan)
    if (!run_done(r.dir)) todo.push_back(r);
  std::cerr << "mc: " << plan.size() << " runs (" << variants.size() << " variant(s) x " << a.runs << " seeds"
            << (shard.count > 1 ? ", shard " + a.shard : "") << "), " << plan.size() - todo.size()
            << " already done, " << todo.size() << " to run with " << a.jobs << " worker(s) into " << out.string()
            << "\n";

  const std::string exe = self_executable();
  std::vector<Task> tasks;
  for (const PlannedRun& r : todo) {
    const fs::path log = out / "logs" / variants[r.variant].name / (r.dir.filename().string() + ".log");
    fs::create_directories(log.parent_path());
    tasks.push_back({worker_argv(exe, a, variants[r.variant], r), log.string()});
  }
  Progress progress(std::cerr, tasks.size(), ::isatty(STDERR_FILENO) == 1);
  std::size_t failed = 0;
  std::vector<std::string> failures;
  run_tasks(tasks, a.jobs, [&](const TaskResult& res) {
    const PlannedRun& r = todo[res.index];
    const std::string what = variants[r.variant].name + "/" + r.dir.filename().string();
    const bool ok = res.ok() && run_done(r.dir);
    if (ok) {
      std::error_code ec;
      fs::remove(tasks[res.index].log_path, ec);
    } else {
      ++failed;
      failures.push_back(what + (res.signal ? " (killed by signal " + std::to_string(res.signal) + ")"
                                            : " (exit code " + std::to_string(res.exit_code) + ")") +
                         "; log: " + tasks[res.index].log_path);
    }
    progress.finished(what, ok);
  });
  progress.done();
  for (const std::string& f : failures) std::cerr << "mc: FAILED " << f << "\n";
  remove_empty_log_folders(out / "logs");

  summarise_folder(out, std::cout, std::cerr);
  return failed ? kExitRun : kExitOk;
}

int run_worker(const WorkerArgs& w) {
  SingleRun run;
  run.scenario_path = w.scenario;
  run.seed = w.seed;
  run.duration_s = w.duration_s;
  run.out_dir = w.out;
  run.program_version = program_version();
  for (const std::string& s : w.set) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos) throw UsageError("--set " + core::common::quoted_value(s) + ": expected KEY=VALUE");
    run.settings.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  run_single(run, load_options());
  return kExitOk;
}

// Maps the errors of the batch commands to exit codes, with a message naming what went wrong.
template <typename F>
int guarded(const char* what, F&& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << what << ": error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitScenario;
  } catch (const std::exception& e) {
    std::cerr << what << ": error: " << e.what() << "\n";
    return kExitRun;
  }
}

}  // namespace

void add_mc_command(CLI::App& app, CommandResult& result) {
  auto a = std::make_shared<McArgs>();
  CLI::App* cmd = app.add_subcommand("mc", "Monte Carlo batch: N seeds of each variant, in parallel, resumable");
  cmd->add_option("SCENARIO", a->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--runs", a->runs, "Seeds per variant (seed = seed-base + run index, the same for every variant)")
      ->check(integer_in(core::config::Range::between(1, kMaxRunsPerVariant)));
  cmd->add_option("--jobs,-j", a->jobs, "Worker processes")->check(CLI::Range(1, 1024));
  cmd->add_option("--out", a->out, "Batch folder (default runs/mc-NAME); re-running skips finished runs");
  cmd->add_option("--duration", a->duration_s, "Simulated seconds per run (overrides run.duration_s)")
      ->check(number_in(scenario::kDurationRange));
  cmd->add_option("--vary", a->vary,
                  "KEY=V1,V2,...: variants setting a scenario key by its dotted path; several --vary give the "
                  "cartesian product")
      ->expected(1)
      ->allow_extra_args(false)  // one value per --vary, so a SCENARIO after it is not taken as a value
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--shard", a->shard, "I/N: only the runs k with k mod N == I (for job arrays; merge afterwards)");
  cmd->add_option("--seed-base", a->seed_base, "Seed of run index 0 (default 1)")->check(seed_value());
  cmd->callback([a, &result] { result.exit_code = guarded("mc", [&] { return run_mc(*a); }); });

  // One run of a batch, started by mc in a worker process. Not for users: hidden from --help.
  auto w = std::make_shared<WorkerArgs>();
  CLI::App* worker = app.add_subcommand("mc-worker", "One run of a batch (internal)");
  worker->group("");
  worker->add_option("SCENARIO", w->scenario)->required();
  worker->add_option("--seed", w->seed)->required()->check(seed_value());
  worker->add_option("--out", w->out)->required();
  worker->add_option("--duration", w->duration_s)->check(number_in(scenario::kDurationRange));
  worker->add_option("--set", w->set)->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  worker->callback([w, &result] { result.exit_code = guarded("mc-worker", [&] { return run_worker(*w); }); });
}

}  // namespace smartobj::sim::cli
