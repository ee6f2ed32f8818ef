#include "sim/cosim/co_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "core/robot/explorer.hpp"
#include "core/robot/mission.hpp"
#include "core/slam/mote_table.hpp"
#include "core/slam/replay_meta.hpp"
#include "sim/camera/camera_port.hpp"
#include "sim/camera/simulated_camera.hpp"
#include "sim/cosim/descriptor_store.hpp"
#include "sim/cosim/mission_frames.hpp"
#include "sim/cosim/mission_setup.hpp"
#include "sim/cosim/mote_scoring.hpp"
#include "sim/cosim/object_scoring.hpp"
#include "sim/cosim/scene_setup.hpp"
#include "sim/cosim/radio_report.hpp"
#include "sim/cosim/radio_setup.hpp"
#include "sim/cosim/robot_setup.hpp"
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
// While particle clouds live during exploration, a map snapshot this often (the clouds are gone by the end).
constexpr Time kCloudSnapshotPeriod = Time::s(20);

// The blocks every smart object's mote holds: none when no mission will ask for them.
std::function<std::vector<core::mote::DescriptorBlock>(const scenario::SceneObject&)> blocks_source(
    const scenario::Scenario& s, const camera::Scene* scene) {
  if (!s.mission || !scene) return [](const scenario::SceneObject&) { return std::vector<core::mote::DescriptorBlock>{}; };
  const camera::CameraConfig config = camera_config(s);
  const auto settings = s.mission->descriptors;
  const auto cache = default_cache_dir();
  return [scene, config, settings, cache](const scenario::SceneObject& o) {
    scenario::DescriptorSettings own = settings;
    if (o.descriptor_method) own.method = *o.descriptor_method;
    for (const auto& solid : scene->objects)
      if (solid.name == o.name) return descriptor_blocks(solid, config, own, cache).blocks;
    throw std::logic_error("no scene solid for object " + o.name);
  };
}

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
  std::optional<camera::Scene> scene;  // what the camera sees (missions only)
  std::vector<SmartObjectMote> object_motes;
  std::optional<camera::SimulatedCamera> cam;
  std::optional<camera::CameraPort> camera_port;
  std::unique_ptr<core::robot::Mission> mission;
  std::unique_ptr<core::robot::Explorer> explorer_only;
  core::robot::Explorer* explorer_ptr = nullptr;
  MoteScoring scoring;
  std::optional<MissionFrames> frames;
  int snapshots = 0;
  Time last_snapshot;
  std::optional<Time> mission_end;
  SightingsInTruth sightings;  // by mote: see score_camera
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
        scene(scenario.mission ? std::optional<camera::Scene>(scene_from_scenario(scenario)) : std::nullopt),
        object_motes(add_object_motes(scenario, medium, timer, streams, blocks_source(scenario, scene ? &*scene : nullptr))),
        scoring(scenario) {
    if (scenario.mission) {
      cam.emplace(*scene, camera_config(scenario), streams.stream("camera").next_u64());
      camera_port.emplace(sim, *cam, [this](Time t) { return world.history().pose_at(t); });
      mission = std::make_unique<core::robot::Mission>(mission_config(scenario), world, odometry, robot_mote, timer,
                                                       *camera_port, streams.stream("slam"));
      explorer_ptr = &mission->explorer();
      frames.emplace(scenario.run.outputs.frames, scenario.run.outputs.video, scenario.camera.frame_rate_hz);
      camera_port->set_truth_sink([this](const camera::CapturedFrame& f) { frames->on_captured(f); });
      mission->set_event_listener([this](const core::robot::MissionEvent& e) { on_mission_event(e); });
      mission->set_recognition_listener(
          [this](const core::ports::CameraFrame& f, const core::vision::Recognition& r, std::uint16_t mote) {
            const auto& motes = explorer().discovery().motes();
            const std::string name = motes.count(mote) ? motes.at(mote).name : std::string();
            frames->on_recognition(f, r, mote, name, core::robot::to_string(mission->phase()), record);
          });
    } else {
      explorer_only = std::make_unique<core::robot::Explorer>(explorer_config(scenario), world, odometry, robot_mote,
                                                              timer, streams.stream("slam"));
      explorer_ptr = explorer_only.get();
    }
    record.scenario = &scenario;
    record.program_version = options.program_version;
    record.events = output::EventLog(scenario.run.outputs.events);
    medium.set_event_callback([this](const radio::RadioEvent& e) { log_radio_event(record.events, e); });
    explorer().discovery().set_discovered_handler([this](const core::robot::DiscoveredMote& m) {
      record.events.add(sim.now(), "mote_discovered", {{"mote", m.id}, {"name", m.name}, {"blocks", m.block_count}});
    });
    const auto log_odometry = [this](const core::ports::OdometryIncrement& inc) { replay.events.push_back(inc); };
    if (mission) mission->set_odometry_listener(log_odometry);
    else explorer().set_odometry_listener(log_odometry);
    explorer().set_camera_fix_listener([this](const core::slam::CameraFix& fix) { replay.events.push_back(fix); });
    explorer().set_heading_fix_listener([this](const core::slam::HeadingFix& fix) { replay.events.push_back(fix); });
    explorer().set_exclusion_listener([this](const core::slam::MoteExclusion& x) { replay.events.push_back(x); });
    explorer().set_observation_listener([this](const core::slam::RangeObservation& obs) {
      replay.events.push_back(obs);
      scoring.record_measurement(obs.mote_id, robot_mote.position());
      record.events.add(sim.now(), "range_observation", {{"mote", obs.mote_id}, {"rssi_dbm", obs.rssi_dbm}});
    });
  }

  core::robot::Explorer& explorer() { return *explorer_ptr; }
  std::size_t route_size() const { return mission ? mission->exploration_route().size() : scenario.route.waypoints.size(); }
  bool finished() const { return mission ? mission->done() : explorer_ptr->driver().follower().finished(); }

  void on_mission_event(const core::robot::MissionEvent& e) {
    record.events.add(sim.now(), "mission_" + e.type, {{"mote", e.mote_id}, {"detail", e.detail}});
    if (e.type == "explored" || e.type == "labelled") snapshot_map(e.type + (e.mote_id ? "_mote" + std::to_string(e.mote_id) : ""));
    if (e.type == "complete") mission_end = sim.now();
    if (e.type == "labelled") score_camera(mission->labels().back());
  }

  // The camera's part of a label: its relative measurement placed at the robot's true pose, which names the
  // object the robot recognised (judge_label) and gives camera_error_m.
  void score_camera(const core::robot::ObjectLabel& l) {
    // A recent fix (the refine frames) from the physics pose history, which spans the last seconds: the
    // 10 Hz truth trajectory may not reach it yet. An older one (a scan sighting) from the trajectory.
    const bool recent = sim.now() - l.seen_at < core::common::Time::s(3);
    const auto pose = recent ? std::optional<core::common::Pose2D>(world.pose_at(l.seen_at))
                             : output::pose_at(record.truth, l.seen_at);
    if (!pose) return;
    const core::common::Point2D p = pose->transform(l.relative);
    sightings[l.mote_id] = p;
  }

  // The map as the robot has it now, as a PNG among the run's files (maps/NN_tSSS_tag.png).
  void snapshot_map(const std::string& tag) {
    if (!scenario.run.outputs.map_png) return;
    output::MapContent map = current_map();
    map.scenario = &scenario;
    std::vector<std::uint8_t> png;
    cv::imencode(".png", output::draw_map(map), png);
    char name[96];
    std::snprintf(name, sizeof name, "maps/%02d_t%04lld_%s.png", snapshots++,
                  static_cast<long long>(std::llround(sim.now().seconds())), tag.c_str());
    record.extra_files[name] = std::string(png.begin(), png.end());
    last_snapshot = sim.now();
  }

  output::MapContent current_map() {
    output::MapContent map;
    map.title = scenario.name + "  seed " + std::to_string(scenario.run.seed) + "  t = " +
                std::to_string(static_cast<long long>(std::llround(sim.now().seconds()))) + " s";
    map.paths.push_back({"odometry", record.odometry, cv::Scalar(40, 40, 220)});
    map.paths.push_back({"SLAM", slam_path, cv::Scalar(200, 120, 0)});
    map.paths.push_back({"true path", record.truth, cv::Scalar(60, 170, 60)});
    map.motes = scoring.map_marks(explorer().slam());
    for (const auto& cloud : explorer().slam().particle_clouds()) {
      std::vector<core::common::Point2D> pts;
      pts.reserve(cloud.particles.size());
      for (const auto& p : cloud.particles) pts.push_back({p.x, p.y});
      map.particle_clouds.push_back(std::move(pts));
    }
    if (mission) map.labels = label_marks(scenario, mission->labels());
    return map;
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
    record.odometry.push_back({sim.now(), explorer().driver().odometry_estimate().pose()});
    slam_path.push_back({sim.now(), explorer().slam().pose()});
    // The follower's target moves on when a waypoint is reached; a finished route's target is past its end.
    // (Comparing the follower's last index with that past-the-end value counted the final waypoint again at
    // every sample for as long as a mission went on after its exploration.)
    const auto& f = explorer().driver().follower();
    const std::size_t target = f.finished() ? route_size() : f.target_index();
    if (target != last_target) {
      ++waypoints_reached;
      record.events.add(sim.now(), "waypoint_reached", {{"index", last_target}, {"lap", f.laps()}});
      last_target = target;
    }
    if (mission && mission->phase() == core::robot::MissionPhase::kExplore && snapshots < 12 &&
        sim.now() - last_snapshot >= kCloudSnapshotPeriod && !explorer().slam().particle_clouds().empty())
      snapshot_map("particles");
  }

  void finish_metrics() {
    const auto truth = world.pose();
    const auto& driver = explorer().driver();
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
    m["slam"] = scoring.summary_json(explorer().slam(), truth);
    for (const auto& o : scenario.objects)
      if (o.is_smart()) replay.truth_motes[*o.mote_id] = {o.pose.x, o.pose.y};
    const auto bounds = scoring.slam_bounds(replay);
    m["motes"] = scoring.motes_json(explorer().slam(), bounds);
    m["radio"] = radio_metrics(medium);
    const auto& ds = explorer().discovery().stats();
    m["discovery"] = {{"hellos_sent", ds.hellos_sent}, {"motes_discovered", explorer().discovery().motes().size()},
                      {"observations", ds.observations}, {"malformed", ds.malformed},
                      {"descriptor_requests", ds.requests_sent}, {"sleeps_sent", ds.sleeps_sent}, {"blocks", ds.blocks}};
    if (mission) {
      m["objects"] = objects_json(scenario, mission->labels(), explorer().slam(), sightings, bounds);
      const LabelCounts counts = count_labels(scenario, mission->labels(), sightings);
      m["false_labels"] = counts.false_labels;
      m["misplaced_labels"] = counts.misplaced_labels;
      m["mission"] = mission_summary_json(m["objects"], counts, mission->done(),
                                          (mission_end ? *mission_end : sim.now()).seconds());
      m["mission"]["frames_described"] = mission->frames_described();
    }
  }

  void finish_map() {
    record.map = current_map();
    record.extra_files["slam.tum"] = output::to_tum(slam_path);
    record.extra_files["motes.csv"] = core::slam::motes_csv(explorer().slam().motes());
    replay.meta.insert(replay.meta.begin(), {"source", "smartobj run " + scenario.name});
    core::slam::write_slam_meta(replay, explorer().slam().config(), scenario.run.seed);  // truth_motes: finish_metrics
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
    if (mission) mission->start();
    else explorer().start();
    sim.run_until(end, [this] { return finished(); });
    on_sample();
    nlohmann::ordered_json end_fields{{"route_finished", explorer().driver().follower().finished()}};
    if (mission) end_fields["mission_done"] = mission->done();
    record.events.add(sim.now(), "run_end", std::move(end_fields));
    finish_metrics();
    finish_map();
    if (frames) frames->finish(record);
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
