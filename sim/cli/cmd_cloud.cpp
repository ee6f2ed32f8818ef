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
#include "core/vision/cloud_block.hpp"
#include "core/vision/descriptor_cloud.hpp"
#include "sim/camera/reference_views.hpp"
#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/scenario_loading.hpp"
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

// The object covers the pixels that differ from the neutral background.
cv::Mat object_mask(const cv::Mat& image, const cv::Scalar& background) {
  cv::Mat diff;
  cv::absdiff(image, background, diff);
  std::vector<cv::Mat> ch;
  cv::split(diff, ch);
  cv::Mat mask = (ch[0] > 8) | (ch[1] > 8) | (ch[2] > 8);
  return mask;
}

std::string hex(const std::vector<std::uint8_t>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  s.reserve(bytes.size() * 2);
  for (std::uint8_t b : bytes) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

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
    camera::ReferenceViewOptions options;
    camera::ReferenceViewRenderer renderer(*solid, cosim::camera_config(*s), options);
    std::vector<core::vision::ReferenceView> views;
    for (const auto& v : renderer.render_ring(args.distances, args.step_deg))
      views.push_back({v.image, object_mask(v.image, options.background_bgr), v.distance_m, v.bearing_rad});
    core::vision::CloudParams params;
    params.byte_budget = args.budget_bytes;
    const auto extractor = core::vision::make_extractor(method);
    const core::vision::DescriptorCloud cloud = core::vision::build_cloud(views, *extractor, params);
    const std::vector<core::vision::Block> blocks = core::vision::cloud_to_blocks(cloud);

    core::mote::MoteConfig mote;
    mote.id = 1;
    mote.name = args.object.substr(0, 16);
    std::size_t bytes = 0;
    for (const auto& b : blocks) {
      mote.blocks.push_back({b.sid, b.data});
      bytes += b.data.size();
    }
    if (const auto problem = core::mote::check(mote)) {
      std::cerr << "error: the cloud does not fit a TMote Sky: " << *problem << "\n";
      return kExitRun;
    }
    // Written whole to a temporary name, then renamed: no half-written block file.
    const std::string temp = args.out + ".partial";
    {
      std::ofstream out(temp, std::ios::binary);
      out << "# smartobj descriptor blocks: sid,hex bytes (core/vision/cloud_block.hpp, format v"
          << static_cast<int>(core::vision::kBlockVersion) << ")\n# object " << args.object << ", method " << args.method
          << ", " << views.size() << " views\nsid,data\n";
      for (const auto& b : blocks) out << b.sid << "," << hex(b.data) << "\n";
      if (!out) throw std::runtime_error("cannot write " + temp);
    }
    std::filesystem::rename(temp, args.out);
    std::cout << args.out << ": " << blocks.size() << " blocks, " << bytes << " bytes, from " << views.size()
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
      ->delimiter(',')->check(CLI::PositiveNumber);
  cmd->add_option("--step-deg", args->step_deg, "Angle between reference views (default 30)")->check(CLI::Range(5.0, 180.0));
  cmd->add_option("--budget-bytes", args->budget_bytes, "Byte budget of the cloud (default 65536)");
  cmd->callback([args, &result] { result.exit_code = run_cloud(*args); });
}

}  // namespace smartobj::sim::cli
