#pragma once
// One function per subcommand registers it on the CLI11 app; its action returns an exit code through
// `result`. main.cpp only lists them.
#include <CLI/CLI.hpp>

namespace smartobj::sim::cli {

struct CommandResult {
  int exit_code = 0;
};

void add_run_command(CLI::App& app, CommandResult& result);
void add_validate_command(CLI::App& app, CommandResult& result);
void add_mc_command(CLI::App& app, CommandResult& result);     // also the hidden mc-worker
void add_merge_command(CLI::App& app, CommandResult& result);
void add_render_command(CLI::App& app, CommandResult& result);
void add_replay_command(CLI::App& app, CommandResult& result);
void add_cloud_command(CLI::App& app, CommandResult& result);
void add_schema_command(CLI::App& app, CommandResult& result);
void add_generate_command(CLI::App& app, CommandResult& result);

}  // namespace smartobj::sim::cli
