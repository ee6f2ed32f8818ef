// smartobj cloud: what an object's manufacturer does once. Reference views of the object are rendered at
// several distances all around it (PAPER.md 4.2: 20-30 degrees apart at 1, 3 and 5 m), their descriptors
// merged into one cloud within a byte budget, and the cloud cut into the blocks the mote stores.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <opencv2/core.hpp>

#include "core/mote/mote_config.hpp"
#include "core/protocol/messages.hpp"
#include "core/vision/cloud_block.hpp"
#include "core/vision/descriptor_cloud.hpp"
#include "sim/camera/reference_views.hpp"
#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/option_checks.hpp"
#include "sim/cli/scenario_loading.hpp"
#include "sim/cosim/descriptor_store.hpp"
#include "sim/cosim/scene_setup.hpp"

namespace smartobj::sim::cli {

namespace {

struct CloudArgs {
  std::string scenario;
  std::string object;
  std::string out;
  std::string method = "mobif";
  std::vector<double> distances{1.0, 3.0, 5.0};
  double step_deg = 30.0;
  std::size_t budget_bytes = 64 * 1024;
};

int run_cloud(const CloudArgs& args) {
  const auto s = load_or_report(args.scenario);
  if (!s) return kExitScenario;
  const camera::Scene scene = cosim::scene_from_scenario(*s);
  const camera::Solid* solid = nullptr;
  for (const auto& o : scene.objects)
    if (o.name == args.object) solid = &o;
  if (!solid) {
    std::cerr << args.scenario << ": error: no object named '" << args.object << "'\n";
    return kExitUsage;
  }
  core::vision::Method method;
  if (args.method == "mobif") method = core::vision::Method::kMobif;
  else if (args.method == "sift") method = core::vision::Method::kSift;
  else if (args.method == "orb") method = core::vision::Method::kOrb;
  else if (args.method == "akaze") method = core::vision::Method::kAkaze;
  else {
    std::cerr << "error: --method: expected mobif, sift, orb or akaze, got '" << args.method << "'\n";
    return kExitUsage;
  }
  try {
    scenario::DescriptorConfig settings;
    settings.method = method;
    settings.distances_m = args.distances;
    settings.step_rad = args.step_deg * 3.14159265358979323846 / 180.0;
    settings.budget_bytes = args.budget_bytes;
    // The same builder the co-simulator stores in each mote (sim/cosim/descriptor_store.hpp).
    const cosim::StoredBlocks built = cosim::build_descriptor_blocks(*solid, cosim::camera_config(*s), settings);
    core::mote::MoteConfig mote;
    mote.id = 1;
    mote.name = core::protocol::hello_name(args.object);
    std::size_t bytes = 0;
    mote.blocks = built.blocks;
    for (const auto& b : mote.blocks) bytes += b.bytes.size();
    if (const auto problem = core::mote::check(mote)) {
      std::cerr << "error: the cloud does not fit a TMote Sky: " << *problem << "\n";
      return kExitRun;
    }
    // Written whole to a temporary name, then renamed: no half-written block file.
    const std::string temp = args.out + ".partial";
    {
      std::ofstream out(temp, std::ios::binary);
      out << cosim::format_block_file(mote.blocks, "object " + args.object + ", method " + args.method + ", " +
                                                       std::to_string(built.views) + " views");
      if (!out) throw std::runtime_error("cannot write " + temp);
    }
    std::filesystem::rename(temp, args.out);
    std::cout << args.out << ": " << mote.blocks.size() << " blocks, " << bytes << " bytes, from " << built.views
              << " reference views of '" << args.object << "' (" << args.method << ")\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << args.scenario << ": error: " << e.what() << "\n";
    return kExitRun;
  }
}

}  // namespace

void add_cloud_command(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<CloudArgs>();
  CLI::App* cmd = app.add_subcommand("cloud", "Build an object's descriptor cloud and the mote blocks holding it");
  cmd->add_option("SCENARIO", args->scenario, "Scenario file (YAML) holding the object")->required();
  cmd->add_option("--object", args->object, "Object name")->required();
  cmd->add_option("--out", args->out, "Output block file (CSV: sid,hex bytes)")->required();
  cmd->add_option("--method", args->method, "mobif (default), sift, orb or akaze");
  cmd->add_option("--distances", args->distances, "Reference distances in metres (default 1,3,5)")
      ->delimiter(',')->check(number_in(range_of<scenario::DescriptorConfig>("distances_m")));
  cmd->add_option("--step-deg", args->step_deg, "Angle between reference views (default 30)")
      ->check(number_in(core::config::Range::between(5.0, 180.0)));
  cmd->add_option("--budget-bytes", args->budget_bytes, "Byte budget of the cloud (default 65536)")
      ->check(integer_in(range_of<scenario::DescriptorConfig>("budget_bytes")));
  cmd->callback([args, &result] { result.exit_code = run_cloud(*args); });
}

}  // namespace smartobj::sim::cli
