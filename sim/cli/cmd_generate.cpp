// `smartobj generate`: a seeded building as a scenario file (sim/generator). The text is loaded through the
// scenario loader before it is written, so a file it writes always loads; one it cannot load is the
// generator's bug (exit 3), never a file left behind.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/option_checks.hpp"
#include "sim/generator/generate_scenario.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "sim/cli/scenario_loading.hpp"

namespace smartobj::sim::cli {

namespace {

struct GenerateArgs {
  generator::GeneratorConfig config;
  long long seed = 0;  // signed, so that a negative seed is refused rather than wrapped
  std::string size;
  std::string lighting = "normal";
  std::string out;
};

// "14x9" -> (14, 9); false when it is not two numbers joined by x.
bool parse_size(const std::string& text, double& w, double& h) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) return false;
  try {
    std::size_t used_w = 0, used_h = 0;
    w = std::stod(text.substr(0, x), &used_w);
    h = std::stod(text.substr(x + 1), &used_h);
    return used_w == x && used_h == text.size() - x - 1;
  } catch (const std::exception&) {
    return false;
  }
}

int write_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.parent_path() / ("." + path.filename().string() + ".partial");
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) {
      std::cerr << tmp.string() << ": error: cannot write it\n";
      return kExitRun;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    std::cerr << path.string() << ": error: cannot write it\n";
    return kExitRun;
  }
  return kExitOk;
}

int run_generate(GenerateArgs& args) {
  generator::GeneratorConfig& c = args.config;
  c.seed = static_cast<std::size_t>(args.seed);
  if (!args.size.empty() && !parse_size(args.size, c.width_m, c.height_m)) {
    std::cerr << "generate: error: --size " << args.size << ": expected WIDTHxHEIGHT in metres (e.g. 14x9)\n";
    return kExitUsage;
  }
  c.lighting = args.lighting == "dim" ? generator::LightingLevel::kDim : generator::LightingLevel::kNormal;
  if (const auto problem = generator::config_problem(c)) {
    std::cerr << "generate: error: " << *problem << "\n";
    return kExitUsage;
  }
  std::string text;
  try {
    text = generator::generate_scenario(c);
  } catch (const generator::GeneratorError& e) {
    std::cerr << "generate: error: " << e.what() << "\n";
    return kExitUsage;
  }
  try {
    scenario::load_scenario_from_string(text, args.out, load_options());
  } catch (const std::exception& e) {
    std::cerr << "generate: internal error: the generated scenario does not load (nothing written): " << e.what() << "\n";
    return kExitRun;
  }
  if (const int rc = write_atomically(args.out, text)) return rc;
  std::cout << args.out << ": generated (" << generator::generate_command(c) << ")\n";
  return kExitOk;
}

}  // namespace

void add_generate_command(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand("generate", "Write a seeded building (rooms, doors, furniture, objects) as a scenario file");
  cmd->add_option("--seed", args->seed, "The building's seed (an integer >= 0)")->required()->check(seed_value());
  cmd->add_option("--size", args->size, "WIDTHxHEIGHT in metres (default 14x9)");
  cmd->add_option("--rooms", args->config.rooms, "Rooms (default 4)");
  cmd->add_option("--objects", args->config.objects, "Smart objects, at most 12 (default 8)");
  cmd->add_option("--dummies", args->config.dummies, "Dummy objects (default 12)");
  cmd->add_option("--lighting", args->lighting, "normal or dim (default normal)")->check(CLI::IsMember({"normal", "dim"}));
  cmd->add_option("--out", args->out, "The scenario file to write")->required();
  cmd->callback([args, &result] { result.exit_code = run_generate(*args); });
}

}  // namespace smartobj::sim::cli
