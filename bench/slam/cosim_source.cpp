#include "bench/slam/cosim_source.hpp"

#include "sim/cosim/co_simulation.hpp"
#include "sim/cosim/mote_scoring.hpp"
#include "sim/cosim/robot_setup.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace smartobj::bench::slam {

struct CoSimSource::Scenario {
  sim::scenario::Scenario s;
};

CoSimSource::CoSimSource(std::string name, const std::string& scenario_path, bool filter_knows_walls)
    : name_(std::move(name)), scenario_(std::make_unique<Scenario>()), filter_knows_walls_(filter_knows_walls) {
  scenario_->s = sim::scenario::load_scenario(scenario_path);
  scenario_->s.mission.reset();  // explore only: the route, HELLO discovery and SLAM
  scenario_->s.run.outputs = {};
  scenario_->s.run.outputs.map_png = false;
  scenario_->s.run.outputs.events = false;
}

CoSimSource::~CoSimSource() = default;

core::slam::EnvironmentBounds CoSimSource::bounds() const {
  const auto& b = scenario_->s.bounds;
  return {b.min.x, b.min.y, b.max.x, b.max.y};
}

core::slam::MotionNoise CoSimSource::odometry_noise() const {
  return sim::cosim::explorer_config(scenario_->s).slam.motion;  // what the run's own filter assumes
}

double CoSimSource::shadowing_decorrelation_m() const { return scenario_->s.radio.channel.decorrelation_distance_m; }

std::optional<sim::scoring::WheelRandomWalk> CoSimSource::true_wheel_noise() const {
  return sim::cosim::true_wheel_noise(scenario_->s.robot);
}

core::ranging::WallLossModel CoSimSource::filter_walls() const {
  return filter_knows_walls_ ? sim::cosim::slam_walls(scenario_->s) : core::ranging::WallLossModel{};
}

core::slam::ReplayLog CoSimSource::generate(std::uint64_t seed, double sigma_db) const {
  sim::scenario::Scenario s = scenario_->s;
  s.radio.channel.shadowing_sigma_db = sigma_db;
  sim::cosim::CoSimulation cosim(s, {seed, std::nullopt, "bench_slam_accuracy"});
  const sim::output::RunRecord record = cosim.run();
  return core::slam::read_replay_log_text(record.extra_files.at("replay.csv"), name_ + " seed " + std::to_string(seed));
}

}  // namespace smartobj::bench::slam
