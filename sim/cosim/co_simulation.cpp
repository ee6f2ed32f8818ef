#include "sim/cosim/co_simulation.hpp"

#include <chrono>
#include <iostream>
#include <optional>
#include <string>

#include "core/robot/discovery.hpp"
#include "core/robot/mission_event.hpp"
#include "sim/cosim/fault_setup.hpp"
#include "sim/cosim/map_animation.hpp"
#include "sim/cosim/map_snapshots.hpp"
#include "sim/cosim/mission_frames.hpp"
#include "sim/cosim/radio_report.hpp"
#include "sim/cosim/run_recorder.hpp"
#include "sim/cosim/run_rig.hpp"
#include "sim/cosim/run_scoring.hpp"

namespace smartobj::sim::cosim {

using core::common::Time;
using Category = scenario::EventCategory;

scenario::Scenario resolve(scenario::Scenario s, const RunConfig& options) {
  if (options.seed) s.run.seed = *options.seed;
  if (options.duration_s) s.run.duration_s = *options.duration_s;
  return s;
}

namespace {

Time period_of_rate(double hz) { return Time::from_seconds(1.0 / hz); }

constexpr Time kTrajectorySamplePeriod = Time::ms(100);

}  // namespace

// The run's parts (rig, recorder, scoring, snapshots, camera frames), the core's reports routed to them,
// and the event loop.
struct CoSimulation::Impl final : core::robot::RobotObserver {
  scenario::Scenario scenario;
  RunConfig options;
  RunRig rig;
  RunRecorder recorder;
  RunScoring scoring;
  MapSnapshots snapshots;
  std::optional<MapAnimation> animation;
  std::optional<MissionFrames> frames;
  std::unique_ptr<faults::FaultInjector> faults;  // null without a `faults:` schedule

  Impl(const scenario::Scenario& s, RunConfig o)
      : scenario(resolve(s, o)),
        options(std::move(o)),
        rig(scenario, options.progress),
        recorder(scenario, options.program_version),
        scoring(scenario),
        snapshots(rig, recorder, scoring.motes()) {
    if (scenario.run.outputs.map_video)
      animation.emplace(rig, recorder, snapshots, Time::from_seconds(scenario.run.outputs.map_video_period_s));
    if (rig.mission) {
      frames.emplace(scenario.run.outputs.frames, scenario.run.outputs.video, scenario.camera.frame_rate_hz);
      rig.camera_port->set_truth_sink([this](const camera::CapturedFrame& f) { frames->on_captured(f); });
    }
    rig.medium.set_event_callback([this](const radio::RadioEvent& e) { log_radio_event(recorder.events(), e); });
    rig.observe_core(this);
    faults = make_fault_injector(rig, recorder.events(),
                                 [this](std::size_t i, const core::common::Pose2D& p) { scoring.object_moved(i, p); });
  }

  Time now() const { return rig.sim.now(); }

  // SLAM's inputs go to the replay log; a range observation is also an event, and its true place a score.
  void on_odometry(const core::ports::OdometryIncrement& inc) override { recorder.slam_input(inc); }
  void on_camera_fix(const core::slam::CameraFix& fix) override { recorder.slam_input(fix); }
  void on_heading_fix(const core::slam::HeadingFix& fix) override { recorder.slam_input(fix); }
  void on_exclusion(const core::slam::MoteExclusion& x) override { recorder.slam_input(x); }
  void on_range_observation(const core::slam::RangeObservation& obs) override {
    // The log holds what the filter reads: a range sensor's ranges, else the RSSI.
    if (scenario.slam.sensor.measures_range() && obs.range_m)
      recorder.slam_input(core::slam::RangeRecord{obs.time, obs.mote_id, *obs.range_m});
    else
      recorder.slam_input(obs);
    scoring.record_measurement(obs.mote_id, rig.robot_mote.position());
    if (recorder.events().wants(Category::kSlam))
      recorder.events().add(now(), Category::kSlam, "range_observation", {{"mote", obs.mote_id}, {"rssi_dbm", obs.rssi_dbm}});
  }

  void on_mote_discovered(const core::robot::DiscoveredMote& m) override {
    if (recorder.events().wants(Category::kDiscovery))
      recorder.events().add(now(), Category::kDiscovery, "mote_discovered",
                            {{"mote", m.id}, {"name", m.name}, {"blocks", m.block_count}});
  }

  void on_mission_event(const core::robot::MissionEvent& e) override {
    using Type = core::robot::MissionEventType;
    const std::string type = core::robot::to_string(e.type);
    if (recorder.events().wants(Category::kMission))
      recorder.events().add(now(), Category::kMission, "mission_" + type, {{"mote", e.mote_id}, {"detail", e.detail}});
    if (e.type == Type::kExplored || e.type == Type::kLabelled)
      snapshots.take(type + (e.mote_id ? "_mote" + std::to_string(e.mote_id) : ""));
    if (e.type == Type::kComplete) scoring.mission_complete(now());
    if (e.type == Type::kLabelled) scoring.score_camera(rig.mission->labels().back(), now(), rig.world, recorder.record().truth);
  }

  void on_recognition(const core::ports::CameraFrame& f, const core::vision::Recognition& r, std::uint16_t mote) override {
    const auto& motes = rig.explorer().discovery().motes();
    const std::string name = motes.count(mote) ? motes.at(mote).name : std::string();
    frames->on_recognition(f, r, mote, name, core::robot::to_string(rig.mission->phase()), recorder.record());
  }

  void on_physics_step() {
    {
      const kernel::CostMeter::Scope scope(&rig.costs, kernel::Cost::kPhysics);
      rig.world.step(scenario.run.physics_step_s);
    }
    recorder.count_contacts(now(), rig.world.contact_count(), rig.world.pose());
  }

  void on_sample() {
    const kernel::CostMeter::Scope scope(&rig.costs, kernel::Cost::kOutput);
    const auto& explorer = rig.explorer();
    recorder.sample(now(), rig.world.pose(), explorer.driver().odometry_estimate().pose(), explorer.slam().pose(),
                    explorer.driver().follower(), rig.route_size());
    snapshots.on_sample();
    if (animation) animation->on_sample();
  }

  // Browsers play only H.264: say once, for every video of the run, when another codec had to do.
  void report_video_codecs() const {
    std::vector<std::pair<std::string, camera::VideoCodec>> videos;
    if (frames && frames->video_codec()) videos.push_back({"camera video", *frames->video_codec()});
    if (animation && animation->video_codec()) videos.push_back({"map video", *animation->video_codec()});
    if (const std::string notice = camera::codec_fallback_notice(videos); !notice.empty() && options.progress)
      *options.progress << scenario.name << ": " << notice << "\n";
  }

  output::RunRecord run() {
    rig.costs.start();
    const Time end = Time::from_seconds(scenario.run.duration_s);
    const Time step = Time::from_seconds(scenario.run.physics_step_s);
    kernel::Simulator& sim = rig.sim;
    if (recorder.events().wants(Category::kRun))
      recorder.events().add(now(), Category::kRun, "run_start", {{"scenario", scenario.name}, {"seed", scenario.run.seed}});
    sim.schedule_periodic(step, step, [this] { on_physics_step(); });
    // Odometry is published after the physics step of the same instant (FIFO at equal times).
    sim.schedule_periodic(step, period_of_rate(scenario.run.odometry_rate_hz), [this] {
      const kernel::CostMeter::Scope scope(&rig.costs, kernel::Cost::kMissionLogic);
      rig.odometry.publish(now());
    });
    sim.schedule_periodic(Time::zero(), kTrajectorySamplePeriod, [this] { on_sample(); });
    rig.start_core();
    if (faults) faults->start();
    sim.run_until(end, [this] { return rig.finished(); });
    output::RunRecord& record = recorder.record();
    {
      const kernel::CostMeter::Scope scope(&rig.costs, kernel::Cost::kOutput);
      finish(record);
    }
    rig.costs.stop();
    record.wall_time_s = rig.costs.total_wall_s();
    record.costs = cost_breakdown();
    return std::move(record);
  }

  // The run's last sample and events, its metrics, map, replay log, videos and frames.
  void finish(output::RunRecord& record) {
    on_sample();
    if (recorder.events().wants(Category::kRun)) {
      nlohmann::ordered_json end_fields{{"route_finished", rig.explorer().driver().follower().finished()}};
      if (rig.mission) end_fields["mission_done"] = rig.mission->done();
      recorder.events().add(now(), Category::kRun, "run_end", end_fields);
    }
    recorder.events().finish();
    scoring.write_metrics(record.metrics, rig, recorder);
    if (faults) record.metrics["faults"] = faults->metrics();
    record.map = snapshots.current_map();
    recorder.finish(rig.explorer().slam());
    if (animation) animation->finish(record);
    if (frames) frames->finish(record);
    report_video_codecs();
  }

  output::CostBreakdown cost_breakdown() const {
    output::CostBreakdown out;
    const kernel::CostMeter& m = rig.costs;
    for (std::size_t i = 0; i < kernel::kCostCount; ++i) {
      const auto c = static_cast<kernel::Cost>(i);
      out.components.push_back({std::string(kernel::to_string(c)), m.wall_s(c), m.cpu_s(c)});
    }
    out.cpu_time_s = m.total_cpu_s();
    out.counts = {{"events_dispatched", rig.sim.dispatched_count()},
                  {"packets_sent", rig.medium.stats().transmissions},
                  {"packets_received", rig.medium.stats().receptions},
                  {"frames_rendered", rig.cam ? rig.cam->frames_rendered() : 0},
                  {"subframes_rendered", rig.cam ? rig.cam->subframes_rendered() : 0},
                  {"frames_described", rig.mission ? static_cast<std::uint64_t>(rig.mission->frames_described()) : 0}};
    return out;
  }
};

CoSimulation::CoSimulation(const scenario::Scenario& scenario, RunConfig options) {
  const auto start = std::chrono::steady_clock::now();
  impl_ = std::make_unique<Impl>(scenario, std::move(options));
  impl_->recorder.record().setup_wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
CoSimulation::~CoSimulation() = default;
output::RunRecord CoSimulation::run() { return impl_->run(); }
const scenario::Scenario& CoSimulation::scenario() const { return impl_->scenario; }

}  // namespace smartobj::sim::cosim
