#include "sim/cosim/run_scoring.hpp"

#include <optional>

#include <algorithm>
#include <cmath>

#include "core/protocol/messages.hpp"
#include "sim/cosim/object_outcome.hpp"
#include "sim/cosim/radio_report.hpp"
#include "sim/cosim/run_recorder.hpp"
#include "sim/cosim/run_rig.hpp"
#include "sim/output/trajectory_errors_json.hpp"

namespace smartobj::sim::cosim {

RunScoring::RunScoring(const scenario::Scenario& s) : scenario_(s), motes_(s) {}

// Each object's outcome (object_outcome.hpp) beside its figures, and their counts in the mission summary.
void RunScoring::add_outcomes(const scenario::Scenario& now, const core::robot::Mission& mission, const std::vector<core::robot::ObjectLabel>& labels,
                              nlohmann::ordered_json& objects, nlohmann::ordered_json& summary) const {
  std::map<std::string, int> counts;
  for (ObjectOutcome o : kAllOutcomes) counts[to_string(o)] = 0;
  const auto& motes = mission.explorer().discovery().motes();
  for (auto& j : objects) {
    const auto id = j["mote_id"].get<std::uint16_t>();
    const scenario::SceneObject* object = nullptr;
    for (const auto& o : now.objects)
      if (o.mote_id == id) object = &o;
    ObjectFacts facts;
    const auto mote = motes.find(id);
    facts.discovered = mote != motes.end() && mote->second.replied;
    // The mission picks its targets by the name the mote replies with.
    const auto& targets = mission.config().targets;
    const std::string name = facts.discovered ? mote->second.name : core::protocol::hello_name(object->name);
    facts.targeted = targets.empty() || std::find(targets.begin(), targets.end(), name) != targets.end();
    facts.labelled = std::any_of(labels.begin(), labels.end(), [&](const auto& l) { return l.mote_id == id; });
    facts.correct = j["correct"].get<bool>();
    facts.placed_right = j["placed_right"].get<bool>();
    if (const auto g = mission.given_up().find(id); g != mission.given_up().end()) facts.given_up = g->second;
    const char* outcome = to_string(object_outcome(*object, facts));
    j["outcome"] = outcome;
    ++counts[outcome];
  }
  nlohmann::ordered_json out;
  for (ObjectOutcome o : kAllOutcomes) out[to_string(o)] = counts[to_string(o)];
  summary["outcomes"] = std::move(out);
}

void RunScoring::object_moved(std::size_t index, const core::common::Pose2D& pose) {
  moved_objects_[index] = pose;
  if (const auto& mote = scenario_.objects.at(index).mote_id) motes_.move_mote(*mote, {pose.x, pose.y});
}

void RunScoring::score_camera(const core::robot::ObjectLabel& l, core::common::Time now, const world::World& world,
                              const core::io::Trajectory& truth) {
  // A recent fix (the refine frames) from the physics pose history, which spans the last seconds: the
  // 10 Hz truth trajectory may not reach it yet. An older one (a scan sighting) from the trajectory.
  const bool recent = now - l.seen_at < core::common::Time::s(3);
  const auto pose = recent ? std::optional<core::common::Pose2D>(world.pose_at(l.seen_at)) : core::io::pose_at(truth, l.seen_at);
  if (!pose) return;
  sightings_[l.mote_id] = pose->transform(l.relative);
}

void RunScoring::write_metrics(nlohmann::ordered_json& m, const RunRig& rig, const RunRecorder& recorder) const {
  const auto truth = rig.world.pose();
  const auto& explorer = rig.explorer();
  const auto& driver = explorer.driver();
  const auto odom = driver.odometry_estimate().pose();
  m["scenario"] = scenario_.name;
  m["seed"] = scenario_.run.seed;
  m["sim_time_s"] = rig.sim.now().seconds();
  m["distance_m"] = rig.world.distance_travelled_m();
  m["odometry_final_error_m"] = std::hypot(truth.x - odom.x, truth.y - odom.y);
  m["odometry_final_heading_error_rad"] = std::abs(core::common::wrap_angle(truth.theta - odom.theta));
  m["waypoints_reached"] = recorder.waypoints_reached();
  m["waypoints_skipped"] = driver.follower().skipped();
  m["laps"] = driver.follower().laps();
  m["route_finished"] = driver.follower().finished();
  m["collisions"] = rig.world.contact_count();
  m["stall_recoveries"] = driver.stall_recovery().recoveries();
  m["stall_retraces"] = driver.stall_recovery().retraces();
  m["events_dispatched"] = rig.sim.dispatched_count();
  m["slam"] = motes_.summary_json(explorer.slam(), truth, rig.medium);
  m["trajectory_errors"] = {{"slam", output::trajectory_errors_json(recorder.slam_path(), recorder.record().truth)},
                            {"odometry", output::trajectory_errors_json(recorder.record().odometry, recorder.record().truth)}};
  const auto bounds = motes_.slam_bounds(recorder.replay());
  m["motes"] = motes_.motes_json(explorer.slam(), bounds);
  m["radio"] = radio_metrics(rig.medium);
  const auto& ds = explorer.discovery().stats();
  m["discovery"] = {{"hellos_sent", ds.hellos_sent}, {"motes_discovered", explorer.discovery().motes().size()},
                    {"observations", ds.observations}, {"malformed", ds.malformed},
                    {"descriptor_requests", ds.requests_sent}, {"sleeps_sent", ds.sleeps_sent}, {"blocks", ds.blocks}};
  if (const auto* mission = rig.mission.get()) {
    // Objects are scored where they stand at the end: a fault may have moved one since the start.
    std::optional<scenario::Scenario> moved;
    if (!moved_objects_.empty()) {
      moved = scenario_;
      for (const auto& [i, pose] : moved_objects_) moved->objects[i].pose = pose;
    }
    const scenario::Scenario& now = moved ? *moved : scenario_;
    const auto labels = mission->labels();
    m["objects"] = objects_json(now, labels, explorer.slam(), sightings_, bounds);
    const LabelCounts counts = count_labels(now, labels, sightings_);
    m["false_labels"] = counts.false_labels;
    m["misplaced_labels"] = counts.misplaced_labels;
    m["mission"] = mission_summary_json(m["objects"], counts, mission->done(),
                                        (mission_end_ ? *mission_end_ : rig.sim.now()).seconds());
    m["mission"]["frames_described"] = mission->frames_described();
    add_outcomes(now, *mission, labels, m["objects"], m["mission"]);
  }
}

}  // namespace smartobj::sim::cosim
