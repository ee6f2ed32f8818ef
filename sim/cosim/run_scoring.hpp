#pragma once
// The run scored against the truth only the simulator sees (metrics.json): the robot's final pose against
// dead reckoning, the mote map (MoteScoring), the radio and discovery counts, and the mission's labels, each
// judged with the camera's own measurement placed at the robot's true pose (object_scoring.hpp).
#include <map>
#include <optional>

#include "core/common/time.hpp"
#include "core/robot/mission.hpp"
#include "sim/cosim/mote_scoring.hpp"
#include "sim/cosim/object_scoring.hpp"
#include "core/io/trajectory.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/world.hpp"

namespace smartobj::sim::cosim {

struct RunRig;
class RunRecorder;

class RunScoring {
 public:
  explicit RunScoring(const scenario::Scenario& scenario);

  const MoteScoring& motes() const { return motes_; }
  // The true position of the robot's mote when a packet of `mote_id` was received.
  void record_measurement(std::uint16_t mote_id, const core::common::Point2D& robot_mote_truth) {
    motes_.record_measurement(mote_id, robot_mote_truth);
  }
  // The camera's part of a label just made: its relative measurement placed at the robot's true pose, which
  // names the object the robot recognised (judge_label) and gives camera_error_m. `truth` is the sampled
  // true trajectory so far.
  void score_camera(const core::robot::ObjectLabel& label, core::common::Time now, const world::World& world,
                    const core::io::Trajectory& truth);
  void mission_complete(core::common::Time now) { mission_end_ = now; }
  // A fault moved object `index` of the scenario (its mote with it): it is scored where it stands at the end.
  void object_moved(std::size_t index, const core::common::Pose2D& pose);

  // Every figure of metrics.json, at the end of the run.
  void write_metrics(nlohmann::ordered_json& m, const RunRig& rig, const RunRecorder& recorder) const;

 private:
  // `now`: the scenario with its objects where they stand at the end.
  void add_outcomes(const scenario::Scenario& now, const core::robot::Mission& mission,
                    const std::vector<core::robot::ObjectLabel>& labels,
                    nlohmann::ordered_json& objects, nlohmann::ordered_json& summary) const;

  const scenario::Scenario& scenario_;
  MoteScoring motes_;
  SightingsInTruth sightings_;  // by mote: see score_camera
  std::optional<core::common::Time> mission_end_;
  std::map<std::size_t, core::common::Pose2D> moved_objects_;  // by index in scenario.objects
};

}  // namespace smartobj::sim::cosim
