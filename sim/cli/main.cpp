// smartobj: the command-line front of the co-simulator. Exit codes: see exit_codes.hpp.
#include <CLI/CLI.hpp>
#include <iostream>

#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/version.hpp"
#include "sim/kernel/allocator_tuning.hpp"

int main(int argc, char** argv) {
  using namespace smartobj::sim::cli;
  smartobj::sim::kernel::tune_allocator_for_frames();
  CLI::App app{"smartobj: discrete-event co-simulator for discovery, localisation and recognition of smart objects"};
  app.set_version_flag("--version", program_version());
  app.require_subcommand(1);
  CommandResult result;
  add_run_command(app, result);
  add_validate_command(app, result);
  add_mc_command(app, result);
  add_merge_command(app, result);
  add_render_command(app, result);
  add_replay_command(app, result);
  add_cloud_command(app, result);
  add_schema_command(app, result);
  add_generate_command(app, result);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;  // --help and --version exit 0; every usage error exits 1
  }
  return result.exit_code;
}
