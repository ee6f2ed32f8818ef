#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "sim/camera/frame_output.hpp"
#include "sim/camera/simulated_camera.hpp"
#include "sim/cli/commands.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/cli/option_checks.hpp"
#include "sim/cli/scenario_loading.hpp"
#include "sim/cosim/scene_setup.hpp"

namespace smartobj::sim::cli {

namespace {

struct RenderArgs {
  std::string scenario;
  std::vector<double> pose;      // x, y, theta
  std::vector<double> velocity;  // v, omega
  double exposure_ms = 0.0;      // 0 = the camera's exposure policy
  std::uint64_t seed = 0;
  std::string out;
};

}  // namespace

void add_render_command(CLI::App& app, CommandResult& result) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render one camera frame of a scenario, sharp or motion-blurred");
  cmd->add_option("SCENARIO", args->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--pose", args->pose, "Robot pose at mid-exposure: x,y,theta (m, m, rad)")
      ->required()->delimiter(',')->expected(3)->check(number_in(core::config::Range::any()));
  cmd->add_option("--velocity", args->velocity, "Robot velocity during the exposure: v,omega (m/s, rad/s)")
      ->delimiter(',')->expected(2)->check(number_in(core::config::Range::any()));
  cmd->add_option("--exposure-ms", args->exposure_ms, "Exposure time (default: the camera's exposure policy)")
      ->check(number_in(camera::kExposureRangeMs));
  cmd->add_option("--seed", args->seed, "Sensor-noise seed")->check(seed_value());
  cmd->add_option("--out", args->out, "Output PNG file")->required();
  cmd->callback([args, &result] {
    const auto s = load_or_report(args->scenario);
    if (!s) {
      result.exit_code = kExitScenario;
      return;
    }
    try {
      const core::common::Pose2D pose{args->pose[0], args->pose[1], args->pose[2]};
      const double v = args->velocity.empty() ? 0.0 : args->velocity[0];
      const double omega = args->velocity.empty() ? 0.0 : args->velocity[1];
      const camera::CapturedFrame frame = camera::render_one_shot(cosim::scene_from_scenario(*s), cosim::camera_config(*s),
                                                                  pose, v, omega, args->exposure_ms, args->seed);
      camera::save_png(args->out, frame.frame.image);
      std::cout << args->out << ": " << frame.frame.image.cols << "x" << frame.frame.image.rows << ", exposure "
                << (frame.frame.exposure_end - frame.frame.exposure_start).milliseconds() << " ms, gain "
                << frame.frame.gain << ", " << frame.subframes << " sub-frame(s)\n";
      result.exit_code = kExitOk;
    } catch (const std::exception& e) {
      std::cerr << args->scenario << ": error: " << e.what() << "\n";
      result.exit_code = kExitRun;
    }
  });
}

}  // namespace smartobj::sim::cli
