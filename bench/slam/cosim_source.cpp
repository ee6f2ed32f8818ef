#include "bench/slam/cosim_source.hpp"

#include <stdexcept>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "sim/cosim/co_simulation.hpp"
#include "sim/cosim/mote_scoring.hpp"
#include "sim/cosim/robot_setup.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace smartobj::bench::slam {

namespace {

// A mission's camera allocates and frees frame-sized buffers several times a second. Run after run in one
// process, glibc's defaults kept handing the heap's top back to the kernel and faulting it in again: an
// office mission took 41 s here (17 s of it in the kernel) against 14 s for `smartobj run`. Keeping freed
// memory in the process: 13.6 s, the same figures.
void keep_freed_memory() {
#ifdef __GLIBC__
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
#endif
}

}  // namespace

struct CoSimSource::Scenario {
  sim::scenario::Scenario s;
};

CoSimSource::CoSimSource(std::string name, const std::string& scenario_path, bool filter_knows_walls, Length length)
    : name_(std::move(name)),
      scenario_(std::make_unique<Scenario>()),
      filter_knows_walls_(filter_knows_walls),
      length_(length) {
  scenario_->s = sim::scenario::load_scenario(scenario_path);
  if (length_ == Length::kExploration) {
    scenario_->s.mission.reset();  // explore only: the route, HELLO discovery and SLAM
  } else if (!scenario_->s.mission) {
    throw std::runtime_error(scenario_path + ": the mission source needs a scenario with a mission");
  } else {
    keep_freed_memory();
  }
  // The route is driven by dead reckoning, not by the filter's own pose: two filter settings compared on the same
  // seed then see the same path and the same packets.
  scenario_->s.route.localisation = core::robot::Localisation::kDeadReckoning;
  scenario_->s.run.outputs = {};
  scenario_->s.run.outputs.map_png = false;
  scenario_->s.run.outputs.events = sim::scenario::EventSelection::none();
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
  // The mission's robot steers by its own map: it is told the channel's sigma, as the benchmark's filters are.
  if (length_ == Length::kMission) s.slam.sigma_db = sigma_db;
  sim::cosim::CoSimulation cosim(s, {seed, std::nullopt, "bench_slam_accuracy"});
  const sim::output::RunRecord record = cosim.run();
  core::slam::ReplayLog log =
      core::slam::read_replay_log_text(record.extra_files.at("replay.csv"), name_ + " seed " + std::to_string(seed));
  keep_radio_only(log);
  return log;
}

}  // namespace smartobj::bench::slam
