#include "bench/slam/run_export_source.hpp"

#include "sim/cosim/co_simulation.hpp"
#include "sim/cosim/robot_setup.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace smartobj::bench::slam {

RunExportSource::RunExportSource(std::string name, const std::string& scenario_path, const Adjust& adjust)
    : name_(std::move(name)),
      scenario_(std::make_unique<sim::scenario::Scenario>(sim::scenario::load_scenario(scenario_path))) {
  if (adjust) adjust(*scenario_);
  scenario_->run.outputs = {};
  scenario_->run.outputs.map_png = false;
  scenario_->run.outputs.events = sim::scenario::EventSelection::none();
}

RunExportSource::~RunExportSource() = default;

core::slam::EnvironmentBounds RunExportSource::bounds() const {
  const auto& b = scenario_->bounds;
  return {b.min.x, b.min.y, b.max.x, b.max.y};
}

core::slam::MotionNoise RunExportSource::odometry_noise() const {
  return sim::cosim::explorer_config(*scenario_).slam.motion;
}

core::slam::ReplayLog RunExportSource::generate(std::uint64_t seed, double sigma_db) const {
  sim::scenario::Scenario s = *scenario_;
  if (sigma_db > 0.0) s.radio.channel.shadowing_sigma_db = s.slam.sigma_db = sigma_db;
  sim::cosim::CoSimulation cosim(s, {seed, std::nullopt, "bench_slam_peer"});
  const sim::output::RunRecord record = cosim.run();
  return core::slam::read_replay_log_text(record.extra_files.at("replay.csv"), name_ + " seed " + std::to_string(seed));
}

void keep_ranges_only(core::slam::ReplayLog& log) {
  std::erase_if(log.events, [](const core::slam::ReplayEvent& e) {
    return !std::holds_alternative<core::slam::RangeObservation>(e) &&
           !std::holds_alternative<core::slam::RangeRecord>(e) &&
           !std::holds_alternative<core::ports::OdometryIncrement>(e);
  });
}

}  // namespace smartobj::bench::slam
