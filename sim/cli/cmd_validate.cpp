#include <iostream>
#include <memory>

#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/scenario_loading.hpp"

namespace smartobj::sim::cli {

namespace {

// ", 1 warning", ", 3 warnings", or nothing.
std::string warning_count(std::size_t n) {
  return n == 0 ? "" : ", " + std::to_string(n) + (n == 1 ? " warning" : " warnings");
}

}  // namespace

void add_validate_command(CLI::App& app, CommandResult& result) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("validate", "Check scenario files without running them");
  cmd->add_option("FILE", *files, "Scenario file(s) (YAML); globs allowed")->required();
  cmd->callback([files, &result] {
    result.exit_code = kExitOk;
    for (const std::string& path : expand_globs(*files)) {
      const auto s = load_or_report(path);
      if (!s) {
        result.exit_code = kExitScenario;
        continue;
      }
      for (const auto& w : s->warnings) std::cerr << w.to_string() << "\n";
      std::size_t smart = 0;
      for (const auto& o : s->objects) smart += o.is_smart();
      std::cout << path << ": ok (" << s->walls.size() << " walls, " << s->furniture.size() << " furniture, " << smart
                << " smart and " << s->objects.size() - smart << " dummy objects, " << s->route.waypoints.size()
                << " waypoints" << warning_count(s->warnings.size()) << ")\n";
    }
  });
}

}  // namespace smartobj::sim::cli
