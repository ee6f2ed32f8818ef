#include "sim/cosim/co_simulation.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "core/robot/explorer.hpp"
#include "sim/cosim/mote_scoring.hpp"
#include "sim/cosim/radio_report.hpp"
#include "sim/cosim/radio_setup.hpp"
#include "sim/cosim/robot_setup.hpp"
#include "sim/cosim/slam_records.hpp"
#include "sim/kernel/kernel_timer.hpp"
#include "sim/kernel/random_streams.hpp"
#include "sim/kernel/simulator.hpp"
#include "sim/radio/medium.hpp"
#include "sim/world/odometry_port.hpp"
#include "sim/world/world.hpp"

namespace smartobj::sim::cosim {

using core::common::Time;

scenario::Scenario resolve(scenario::Scenario s, const RunOptions& options) {
  if (options.seed) s.run.seed = *options.seed;
  if (options.duration_s) s.run.duration_s = *options.duration_s;
  return s;
}

namespace {

Time period_of_rate(double hz) { return Time::from_seconds(1.0 / hz); }

constexpr Time kTrajectorySamplePeriod = Time::ms(100);

}  // namespace

struct CoSimulation::Impl {
  scenario::Scenario scenario;
  RunOptions options;
  kernel::Simulator sim;
  kernel::RandomStreams streams;
  world::World world;
  kernel::KernelTimer timer;
  world::OdometryPort odometry;
  radio::Medium medium;
  radio::RadioNode& robot_mote;
  std::vector<SmartObjectMote> object_motes;
  core::robot::Explorer explorer;
  MoteScoring scoring;
  output::RunRecord record;
  output::Trajectory slam_path;
  core::slam::ReplayLog replay;  // SLAM's exact input sequence, for `smartobj replay`
  std::uint64_t contacts_seen = 0;
  std::size_t last_target = 0;
  std::size_t waypoints_reached = 0;

  Impl(const scenario::Scenario& s, RunOptions o)
      : scenario(resolve(s, o)),
        options(std::move(o)),
        streams(scenario.run.seed),
        world(scenario, streams.stream("world.encoders")),
        timer(sim),
        odometry(world),
        medium(sim, scenario.radio, streams, radio_walls(scenario)),
        robot_mote(medium.add_node(kRobotMoteAddress, robot_mote_position(world, scenario.robot.mote_mount))),
        object_motes(add_object_motes(scenario, medium, timer, streams,
                                      [](const scenario::SceneObject&) { return std::vector<core::mote::DescriptorBlock>{}; })),
        explorer(explorer_config(scenario), world, odometry, robot_mote, timer, streams.stream("slam")),
        scoring(scenario) {
    record.scenario = &scenario;
    record.program_version = options.program_version;
    record.events = output::EventLog(scenario.run.outputs.events);
    medium.set_event_callback([this](const radio::RadioEvent& e) { log_radio_event(record.events, e); });
    explorer.discovery().set_discovered_handler([this](const core::robot::DiscoveredMote& m) {
      record.events.add(sim.now(), "mote_discovered", {{"mote", m.id}, {"name", m.name}, {"blocks", m.block_count}});
    });
    explorer.set_odometry_listener([this](const core::ports::OdometryIncrement& inc) { replay.events.push_back(inc); });
    explorer.set_observation_listener([this](const core::slam::RangeObservation& obs) {
      replay.events.push_back(obs);
      scoring.record_measurement(obs.mote_id, robot_mote.position());
      record.events.add(sim.now(), "range_observation", {{"mote", obs.mote_id}, {"rssi_dbm", obs.rssi_dbm}});
    });
  }

  void on_physics_step() {
    world.step(scenario.run.physics_step_s);
    if (world.contact_count() != contacts_seen) {
      contacts_seen = world.contact_count();
      const auto p = world.pose();
      record.events.add(sim.now(), "collision", {{"x", p.x}, {"y", p.y}});
    }
  }

  void on_sample() {
    record.truth.push_back({sim.now(), world.pose()});
    replay.truth_poses.push_back({sim.now(), world.pose()});
    record.odometry.push_back({sim.now(), explorer.driver().odometry_estimate().pose()});
    slam_path.push_back({sim.now(), explorer.slam().pose()});
    const auto& f = explorer.driver().follower();
    if (f.target_index() != last_target || (f.finished() && last_target != scenario.route.waypoints.size())) {
      ++waypoints_reached;
      record.events.add(sim.now(), "waypoint_reached", {{"index", last_target}, {"lap", f.laps()}});
      last_target = f.finished() ? scenario.route.waypoints.size() : f.target_index();
    }
  }

  void finish_metrics() {
    const auto truth = world.pose();
    const auto& driver = explorer.driver();
    const auto odom = driver.odometry_estimate().pose();
    auto& m = record.metrics;
    m["scenario"] = scenario.name;
    m["seed"] = scenario.run.seed;
    m["sim_time_s"] = sim.now().seconds();
    m["distance_m"] = world.distance_travelled_m();
    m["odometry_final_error_m"] = std::hypot(truth.x - odom.x, truth.y - odom.y);
    m["odometry_final_heading_error_rad"] = std::abs(core::common::wrap_angle(truth.theta - odom.theta));
    m["waypoints_reached"] = waypoints_reached;
    m["laps"] = driver.follower().laps();
    m["route_finished"] = driver.follower().finished();
    m["collisions"] = world.contact_count();
    m["stall_recoveries"] = driver.stall_recovery().recoveries();
    m["events_dispatched"] = sim.dispatched_count();
    m["slam"] = scoring.summary_json(explorer.slam(), truth);
    m["motes"] = scoring.motes_json(explorer.slam());
    m["radio"] = radio_metrics(medium);
    const auto& ds = explorer.discovery().stats();
    m["discovery"] = {{"hellos_sent", ds.hellos_sent}, {"motes_discovered", explorer.discovery().motes().size()},
                      {"observations", ds.observations}, {"malformed", ds.malformed}};
  }

  void finish_map() {
    record.map.title = scenario.name + "  seed " + std::to_string(scenario.run.seed) + "  t = " +
                       std::to_string(static_cast<long long>(std::llround(sim.now().seconds()))) + " s";
    record.map.paths.push_back({"odometry", record.odometry, cv::Scalar(40, 40, 220)});
    record.map.paths.push_back({"SLAM", slam_path, cv::Scalar(200, 120, 0)});
    record.map.paths.push_back({"true path", record.truth, cv::Scalar(60, 170, 60)});
    record.map.motes = scoring.map_marks(explorer.slam());
    for (const auto& cloud : explorer.slam().particle_clouds()) {
      std::vector<core::common::Point2D> pts;
      pts.reserve(cloud.particles.size());
      for (const auto& p : cloud.particles) pts.push_back({p.x, p.y});
      record.map.particle_clouds.push_back(std::move(pts));
    }
    record.extra_files["slam.tum"] = output::to_tum(slam_path);
    record.extra_files["motes.csv"] = motes_csv(explorer.slam().motes());
    replay.meta.insert(replay.meta.begin(), {"source", "smartobj run " + scenario.name});
    add_slam_meta(replay, explorer.slam().config(), scenario.run.seed);
    for (const auto& o : scenario.objects)
      if (o.is_smart()) replay.truth_motes[*o.mote_id] = {o.pose.x, o.pose.y};
    std::ostringstream text;
    core::slam::write_replay_log(text, replay);
    record.extra_files["replay.csv"] = text.str();
  }

  output::RunRecord run() {
    const auto wall_start = std::chrono::steady_clock::now();
    const Time end = Time::from_seconds(scenario.run.duration_s);
    const Time step = Time::from_seconds(scenario.run.physics_step_s);
    record.events.add(sim.now(), "run_start", {{"scenario", scenario.name}, {"seed", scenario.run.seed}});
    sim.schedule_periodic(step, step, [this] { on_physics_step(); });
    // Odometry is published after the physics step of the same instant (FIFO at equal times).
    sim.schedule_periodic(step, period_of_rate(scenario.run.odometry_rate_hz), [this] { odometry.publish(sim.now()); });
    sim.schedule_periodic(Time::zero(), kTrajectorySamplePeriod, [this] { on_sample(); });
    explorer.start();
    sim.run_until(end, [this] { return explorer.driver().follower().finished(); });
    on_sample();
    record.events.add(sim.now(), "run_end", {{"route_finished", explorer.driver().follower().finished()}});
    finish_metrics();
    finish_map();
    record.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return std::move(record);
  }
};

CoSimulation::CoSimulation(const scenario::Scenario& scenario, RunOptions options)
    : impl_(std::make_unique<Impl>(scenario, std::move(options))) {}
CoSimulation::~CoSimulation() = default;
output::RunRecord CoSimulation::run() { return impl_->run(); }
const scenario::Scenario& CoSimulation::scenario() const { return impl_->scenario; }

}  // namespace smartobj::sim::cosim
