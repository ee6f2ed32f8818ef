#pragma once
// Scores the mission's labels against the truth only the simulator knows. A label names the true object
// nearest to its position (within kAssociationRadiusM): it is correct when that object carries the
// labelled mote; a label on a dummy, on another smart object or on nothing is a false label.
#include <map>

#include <nlohmann/json.hpp>

#include "core/robot/mission.hpp"
#include "core/slam/range_only_slam.hpp"
#include "sim/output/map_picture.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

inline constexpr double kAssociationRadiusM = 0.75;

struct LabelVerdict {
  const scenario::SceneObject* seen = nullptr;  // nearest true object within the radius, or null
  bool correct = false;
};
LabelVerdict judge_label(const scenario::Scenario& s, const core::robot::ObjectLabel& label);

// One entry per smart object of the scenario, in scenario order: name, mote_id, recognized, correct,
// time_s, coarse_error_m (radio only: the estimate the robot set out with, else SLAM's final one),
// refined_error_m (after the camera; null when not recognised), camera_error_m (the camera's relative
// measurement placed at the robot's true pose: the refined error without the dead-reckoning drift),
// refined, in_map (the label is the mote's fused map estimate) and refined_crlb_m (for a label in the map:
// the bound on that estimate, `slam_bounds` from MoteScoring::slam_bounds; else null).
nlohmann::ordered_json objects_json(const scenario::Scenario& s, const std::vector<core::robot::ObjectLabel>& labels,
                                    const core::slam::RangeOnlySlam& slam,
                                    const std::map<std::uint16_t, double>& camera_errors,
                                    const std::map<std::uint16_t, double>& slam_bounds);
int false_labels(const scenario::Scenario& s, const std::vector<core::robot::ObjectLabel>& labels);
// Summary figures: counts, mean errors, mission time.
nlohmann::ordered_json mission_summary_json(const nlohmann::ordered_json& objects, int false_labels,
                                            bool complete, double time_s);
std::vector<output::ObjectLabelMark> label_marks(const scenario::Scenario& s,
                                                 const std::vector<core::robot::ObjectLabel>& labels);

}  // namespace smartobj::sim::cosim
