// The mission's targets: which mote to go to next (TargetQueue, over the motes that replied, at their radio
// estimates pulled inside the building), how a target ends (labelled elsewhere, or given up here, with what a
// failed search tells SLAM), and the labels as the map has them now.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/robot/mission.hpp"
#include "core/robot/mission_target.hpp"

namespace smartobj::core::robot {

Point2D Mission::clamped_to_bounds(const slam::MoteEstimate& est) const {
  const auto& b = config_.explore.slam.bounds;
  const double m = config_.estimate_bounds_margin_m;
  return {std::clamp(est.mean.x(), b.min_x + m, b.max_x - m), std::clamp(est.mean.y(), b.min_y + m, b.max_y - m)};
}

void Mission::choose_target() {
  target_.reset();
  leg_.reset();
  leg_goal_.reset();
  probe_ = {};
  target_probes_ = 0;
  replan_pending_ = false;
  // Learned obstacles are forgotten with the target: most are drift-displaced walls, and kept for good
  // they pile up in door openings until a room cannot be reached any more.
  if (config_.floor_plan && planner_ && planner_->floor_plan().boxes.size() != config_.floor_plan->boxes.size())
    planner_.emplace(*config_.floor_plan, config_.planner);
  const Pose2D here = pose();
  const auto next = queue_.next({here.x, here.y}, candidates());
  if (!next) {
    for (const auto& name : config_.targets) {
      const bool labelled = std::any_of(labels_.begin(), labels_.end(), [&](const ObjectLabel& l) { return l.name == name; });
      if (!labelled) emit(Event::kNotFound, 0, name);
    }
    command(0, 0);
    set_phase(MissionPhase::kDone);
    // Whatever was not labelled is named with why, so a mission that ends early says so.
    std::string detail = std::to_string(labels_.size()) + " objects labelled";
    for (const auto& [id, why] : given_up_) {
      const bool labelled = std::any_of(labels_.begin(), labels_.end(), [&](const ObjectLabel& l) { return l.mote_id == id; });
      if (!labelled) detail += "; mote " + std::to_string(id) + " given up: " + why.reason;
    }
    emit(Event::kComplete, 0, detail);
    return;
  }
  const std::uint16_t best = next->id;
  const Point2D best_estimate = next->estimate;
  target_ = std::make_unique<Target>();
  target_->id = best;
  target_->name = explorer_.discovery().motes().at(best).name;
  target_->coarse = best_estimate;
  target_->ring_centre = best_estimate;
  if (const auto before = next->searched_before)
    emit(Event::kRetry, best,
         "its estimate moved " + fixed(std::hypot(best_estimate.x - before->x, best_estimate.y - before->y)) +
             " m since the search at " + xy(*before));
  else if (const auto failed = next->transfer_failed_at)
    emit(Event::kRetry, best, "its mote is heard again since its transfer failed at " + fixed(failed->seconds(), 1) + " s");
  else if (next->retry)
    emit(Event::kRetry, best, "no viewpoint was reached before; from " + xy({here.x, here.y}) + " now");
  emit(Event::kTargetChosen, target_->id, target_->name + " near " + xy(best_estimate));
  if (explorer_.discovery().motes().at(best).block_count == 0) {
    give_up("its mote holds no descriptors");
    return;
  }
  if (!go_to_next_viewpoint()) give_up("no reachable viewpoint", true);
}

std::vector<Candidate> Mission::candidates() const {
  std::vector<Candidate> out;
  for (const auto& [id, m] : explorer_.discovery().motes()) {
    if (!m.replied) continue;
    if (!config_.targets.empty() &&
        std::find(config_.targets.begin(), config_.targets.end(), m.name) == config_.targets.end())
      continue;
    if (const auto est = explorer_.slam().mote(id)) out.push_back({id, clamped_to_bounds(*est), m.last_heard});
  }
  return out;
}

// A label from the map (label_from_map) is the mote in the map: later packets, fixes of other objects and the
// robot's own corrections move it on.
std::vector<ObjectLabel> Mission::labels() const {
  std::vector<ObjectLabel> out = labels_;
  for (auto& l : out) {
    if (!l.in_map) continue;
    // A mote that left the map since (re-initialised) keeps the label where it was.
    const auto est = explorer_.slam().mote(l.mote_id);
    if (est && est->initialised) l.position = {est->mean.x(), est->mean.y()};
  }
  return out;
}

void Mission::exclude_searched_place(const Target& t) {
  if (!(config_.not_seen_radius_m > 0.0) || t.failed_sweeps < config_.exclusion_min_failed_sweeps) return;
  slam::MoteExclusion e;
  e.time = timer_.now();
  e.mote_id = t.id;
  e.x_m = t.ring_centre.x;
  e.y_m = t.ring_centre.y;
  e.radius_m = config_.not_seen_radius_m;
  explorer_.observe_exclusion(e);
  emit(Event::kExcluded, t.id, "not within " + fixed(e.radius_m) + " m of " + xy(t.ring_centre) + " after " +
                                   std::to_string(t.failed_sweeps) + " sweeps");
}

void Mission::give_up(const std::string& reason, bool search_failed) {
  const std::uint16_t id = target_ ? target_->id : 0;
  // Also when the sweeps were followed by a viewpoint that could not be reached: they saw nothing all the same.
  if (target_ && search_failed) exclude_searched_place(*target_);
  if (target_ && search_failed && target_->failed_sweeps == 0) queue_.unreached(id);
  else if (target_ && search_failed) queue_.search_failed(id, target_->ring_centre);
  else if (target_) queue_.done(id);
  if (target_) {
    const GiveUpKind kind = !search_failed              ? GiveUpKind::kTransfer
                            : target_->failed_sweeps == 0 ? GiveUpKind::kUnreachable
                                                          : GiveUpKind::kNotSeen;
    given_up_[id] = {kind, reason, target_->coarse};
  }
  emit(Event::kGaveUp, id, reason);
  command(0, 0);
  choose_target();
}

void Mission::give_up_for_now(GiveUpKind kind, const std::string& reason) {
  const std::uint16_t id = target_->id;
  if (kind == GiveUpKind::kTransfer) queue_.transfer_failed(id, timer_.now());
  else queue_.unreached(id);
  given_up_[id] = {kind, reason, target_->coarse};
  emit(Event::kGaveUp, id, reason);
  command(0, 0);
  choose_target();
}

}  // namespace smartobj::core::robot
