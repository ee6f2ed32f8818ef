#pragma once
// Scores the mission's labels against the truth only the simulator knows. Two questions, kept apart:
//  - Association: which object did the robot recognise and label? The camera's fix of the label, placed at
//    the robot's true pose when it was taken, names the true object nearest to it (within
//    kAssociationRadiusM). The label is correct when that object carries the labelled mote; a label of a
//    dummy, of another smart object or of nothing is a false label.
//  - Placement: where did the robot put it? The true object nearest the label's map position. When the map
//    has drifted this can be a neighbour even though the robot recognised the right object; such a label is
//    misplaced. Its size is refined_error_m; the count is reported apart (misplaced_labels).
// Judging association by the map position instead would count every drift of the SLAM pose larger than the
// gap between two objects as a recognition failure, which it is not.
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/robot/mission.hpp"
#include "core/slam/range_only_slam.hpp"
#include "sim/output/map_picture.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

inline constexpr double kAssociationRadiusM = 0.75;

// By mote: the camera's fix of its label (ObjectLabel::relative) placed at the robot's true pose at
// ObjectLabel::seen_at. A label without one (no true pose on record) cannot be credited.
using SightingsInTruth = std::map<std::uint16_t, core::common::Point2D>;

struct LabelVerdict {
  const scenario::SceneObject* recognised = nullptr;  // nearest true object to the sighting in truth, or null
  const scenario::SceneObject* placed_on = nullptr;   // nearest true object to the label's position, or null
  bool correct = false;       // `recognised` carries the labelled mote
  bool placed_right = false;  // `placed_on` carries the labelled mote
};
LabelVerdict judge_label(const scenario::Scenario& s, const core::robot::ObjectLabel& label,
                         const SightingsInTruth& sightings);

// One entry per smart object of the scenario, in scenario order: name, mote_id, recognised, correct,
// placed_right (see LabelVerdict), time_s, coarse_error_m (radio only: the estimate the robot set out with,
// else SLAM's final one), refined_error_m (after the camera; null when not recognised), camera_error_m (the
// camera's relative measurement placed at the robot's true pose: the refined error without the dead-reckoning
// drift), refined, in_map (the label is the mote's fused map estimate) and refined_crlb_m (for a label in the
// map: the bound on that estimate, `slam_bounds` from MoteScoring::slam_bounds; else null).
nlohmann::ordered_json objects_json(const scenario::Scenario& s, const std::vector<core::robot::ObjectLabel>& labels,
                                    const core::slam::RangeOnlySlam& slam,
                                    const SightingsInTruth& sightings,
                                    const std::map<std::uint16_t, double>& slam_bounds);
struct LabelCounts {
  int false_labels = 0;      // labels not `correct`
  int misplaced_labels = 0;  // labels not `placed_right`
};
LabelCounts count_labels(const scenario::Scenario& s, const std::vector<core::robot::ObjectLabel>& labels,
                         const SightingsInTruth& sightings);
// Summary figures: counts, mean errors, mission time.
nlohmann::ordered_json mission_summary_json(const nlohmann::ordered_json& objects, LabelCounts counts, bool complete,
                                            double time_s);
// Drawn where the map puts them, so coloured by placement.
std::vector<output::ObjectLabelMark> label_marks(const scenario::Scenario& s,
                                                 const std::vector<core::robot::ObjectLabel>& labels);

}  // namespace smartobj::sim::cosim
