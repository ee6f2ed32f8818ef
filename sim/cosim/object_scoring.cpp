#include "sim/cosim/object_scoring.hpp"

#include <cmath>

namespace smartobj::sim::cosim {

namespace {

double distance(const scenario::SceneObject& o, core::common::Point2D p) { return std::hypot(o.pose.x - p.x, o.pose.y - p.y); }

const scenario::SceneObject* nearest_object(const scenario::Scenario& s, core::common::Point2D p) {
  const scenario::SceneObject* found = nullptr;
  double best = kAssociationRadiusM;
  for (const auto& o : s.objects) {
    const double d = distance(o, p);
    if (d <= best) {
      best = d;
      found = &o;
    }
  }
  return found;
}

bool carries(const scenario::SceneObject* o, std::uint16_t mote_id) { return o && o->mote_id == mote_id; }

}  // namespace

LabelVerdict judge_label(const scenario::Scenario& s, const core::robot::ObjectLabel& label,
                         const SightingsInTruth& sightings) {
  LabelVerdict v;
  if (const auto seen = sightings.find(label.mote_id); seen != sightings.end())
    v.recognised = nearest_object(s, seen->second);
  v.placed_on = nearest_object(s, label.position);
  v.correct = carries(v.recognised, label.mote_id);
  v.placed_right = carries(v.placed_on, label.mote_id);
  return v;
}

nlohmann::ordered_json objects_json(const scenario::Scenario& s, const std::vector<core::robot::ObjectLabel>& labels,
                                    const core::slam::RangeOnlySlam& slam,
                                    const SightingsInTruth& sightings,
                                    const std::map<std::uint16_t, double>& slam_bounds) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& o : s.objects) {
    if (!o.is_smart()) continue;
    nlohmann::ordered_json j;
    j["name"] = o.name;
    j["mote_id"] = *o.mote_id;
    const core::robot::ObjectLabel* label = nullptr;
    for (const auto& l : labels)
      if (l.mote_id == *o.mote_id) label = &l;
    const LabelVerdict verdict = label ? judge_label(s, *label, sightings) : LabelVerdict{};
    j["recognised"] = label != nullptr;
    j["correct"] = verdict.correct;
    j["placed_right"] = verdict.placed_right;
    j["time_s"] = label ? nlohmann::ordered_json(label->time.seconds()) : nlohmann::ordered_json(nullptr);
    if (label) {
      j["coarse_error_m"] = distance(o, label->coarse);
    } else if (const auto est = slam.mote(*o.mote_id)) {
      j["coarse_error_m"] = distance(o, {est->mean.x(), est->mean.y()});
    } else {
      j["coarse_error_m"] = nullptr;
    }
    j["refined_error_m"] = label ? nlohmann::ordered_json(distance(o, label->position)) : nlohmann::ordered_json(nullptr);
    const auto seen = sightings.find(*o.mote_id);
    j["camera_error_m"] = label && seen != sightings.end() ? nlohmann::ordered_json(distance(o, seen->second))
                                                           : nlohmann::ordered_json(nullptr);
    j["refined"] = label != nullptr && label->refined;
    j["in_map"] = label != nullptr && label->in_map;
    const auto bound = slam_bounds.find(*o.mote_id);
    j["refined_crlb_m"] = label && label->in_map && bound != slam_bounds.end() && std::isfinite(bound->second)
                              ? nlohmann::ordered_json(bound->second)
                              : nlohmann::ordered_json(nullptr);
    list.push_back(std::move(j));
  }
  return list;
}

LabelCounts count_labels(const scenario::Scenario& s, const std::vector<core::robot::ObjectLabel>& labels,
                         const SightingsInTruth& sightings) {
  LabelCounts n;
  for (const auto& l : labels) {
    const LabelVerdict v = judge_label(s, l, sightings);
    n.false_labels += v.correct ? 0 : 1;
    n.misplaced_labels += v.placed_right ? 0 : 1;
  }
  return n;
}

nlohmann::ordered_json mission_summary_json(const nlohmann::ordered_json& objects, LabelCounts counts, bool complete,
                                            double time_s) {
  int recognised = 0, correct = 0, placed_right = 0, coarse_n = 0, refined_n = 0, camera_n = 0, bound_n = 0;
  double coarse = 0, refined = 0, camera = 0, bound = 0;
  for (const auto& o : objects) {
    recognised += o["recognised"].get<bool>();
    correct += o["correct"].get<bool>();
    placed_right += o["placed_right"].get<bool>();
    if (!o["coarse_error_m"].is_null()) coarse += o["coarse_error_m"].get<double>(), ++coarse_n;
    if (!o["refined_error_m"].is_null()) refined += o["refined_error_m"].get<double>(), ++refined_n;
    if (!o["camera_error_m"].is_null()) camera += o["camera_error_m"].get<double>(), ++camera_n;
    if (!o["refined_crlb_m"].is_null()) bound += o["refined_crlb_m"].get<double>(), ++bound_n;
  }
  nlohmann::ordered_json j;
  j["complete"] = complete;
  j["time_s"] = time_s;
  j["objects"] = objects.size();
  j["recognised"] = recognised;
  j["correct"] = correct;
  j["placed_right"] = placed_right;
  j["false_labels"] = counts.false_labels;
  j["misplaced_labels"] = counts.misplaced_labels;
  j["mean_coarse_error_m"] = coarse_n ? nlohmann::ordered_json(coarse / coarse_n) : nlohmann::ordered_json(nullptr);
  j["mean_refined_error_m"] = refined_n ? nlohmann::ordered_json(refined / refined_n) : nlohmann::ordered_json(nullptr);
  j["mean_camera_error_m"] = camera_n ? nlohmann::ordered_json(camera / camera_n) : nlohmann::ordered_json(nullptr);
  // The mean bound of the labels in the map: what the refined error could be at best with these sensors.
  j["mean_refined_crlb_m"] = bound_n ? nlohmann::ordered_json(bound / bound_n) : nlohmann::ordered_json(nullptr);
  return j;
}

std::vector<output::ObjectLabelMark> label_marks(const scenario::Scenario& s,
                                                 const std::vector<core::robot::ObjectLabel>& labels) {
  std::vector<output::ObjectLabelMark> marks;
  for (const auto& l : labels)
    marks.push_back({std::to_string(l.mote_id) + " " + l.name, l.position, judge_label(s, l, {}).placed_right});
  return marks;
}

}  // namespace smartobj::sim::cosim
