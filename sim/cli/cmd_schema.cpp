// `smartobj schema`: the tables of every setting with a field list, as scenarios/README.md and
// core/slam/REPLAY_FORMAT.md hold them; `--update` rewrites those two files' generated blocks in place.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/scenario/schema_doc.hpp"

namespace smartobj::sim::cli {

namespace {

struct SchemaArgs {
  bool update = false;
  std::string root = ".";
};

int update_file(const std::filesystem::path& path, const std::string& block) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << path.string() << ": error: cannot read it\n";
    return kExitRun;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string updated;
  try {
    updated = scenario::replace_generated_block(text.str(), block);
  } catch (const std::exception& e) {
    std::cerr << path.string() << ": error: " << e.what() << "\n";
    return kExitScenario;
  }
  const auto tmp = path.string() + ".partial";
  {
    std::ofstream out(tmp);
    out << updated;
    if (!out) {
      std::cerr << tmp << ": error: write failed\n";
      return kExitRun;
    }
  }
  std::filesystem::rename(tmp, path);
  std::cout << path.string() << ": generated keys updated\n";
  return kExitOk;
}

int run_schema_command(const SchemaArgs& args) {
  if (!args.update) {
    std::cout << "## Scenario keys\n" << scenario::scenario_keys_markdown() << "## Replay meta keys (settings)\n"
              << scenario::replay_meta_keys_markdown();
    return kExitOk;
  }
  const std::filesystem::path root(args.root);
  if (int rc = update_file(root / "scenarios/README.md", scenario::scenario_keys_markdown())) return rc;
  return update_file(root / "core/slam/REPLAY_FORMAT.md", scenario::replay_meta_keys_markdown());
}

}  // namespace

void add_schema_command(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<SchemaArgs>();
  CLI::App* cmd = app.add_subcommand("schema", "Print the table of every setting (key, default, unit, range, meaning)");
  cmd->add_flag("--update", args->update,
                "Rewrite the generated tables of scenarios/README.md and core/slam/REPLAY_FORMAT.md under --root");
  cmd->add_option("--root", args->root, "The project's root folder (default: the current folder)");
  cmd->callback([args, &result] { result.exit_code = run_schema_command(*args); });
}

}  // namespace smartobj::sim::cli
