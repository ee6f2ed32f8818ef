#include "core/robot/mission.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "core/robot/coverage_route.hpp"
#include "core/robot/mission_target.hpp"
#include "core/robot/object_sighting.hpp"
#include "core/vision/cloud_block.hpp"
#include "core/vision/mobif.hpp"
#include "core/vision/opencv_extractors.hpp"

namespace smartobj::core::robot {

Point2D Mission::clamped_to_bounds(const slam::MoteEstimate& est) const {
  const auto& b = config_.explore.slam.bounds;
  const double m = config_.estimate_bounds_margin_m;
  return {std::clamp(est.mean.x(), b.min_x + m, b.max_x - m), std::clamp(est.mean.y(), b.min_y + m, b.max_y - m)};
}

const char* to_string(MissionPhase p) {
  switch (p) {
    case MissionPhase::kExplore: return "explore";
    case MissionPhase::kTravel: return "travel";
    case MissionPhase::kTransfer: return "transfer";
    case MissionPhase::kScan: return "scan";
    case MissionPhase::kApproach: return "approach";
    case MissionPhase::kRefine: return "refine";
    case MissionPhase::kDone: return "done";
  }
  return "?";
}

namespace {

// The route to explore: the scenario's, or a coverage pattern over the environment.
MissionConfig with_route(MissionConfig c) {
  if (!c.explore.route.waypoints.empty()) return c;
  FloorPlan plan;
  if (c.floor_plan) {
    plan = *c.floor_plan;
  } else {
    plan.min = {c.explore.slam.bounds.min_x, c.explore.slam.bounds.min_y};
    plan.max = {c.explore.slam.bounds.max_x, c.explore.slam.bounds.max_y};
  }
  std::optional<GridPlanner> planner;
  if (c.floor_plan) planner.emplace(plan, c.planner);
  c.explore.route.waypoints = coverage_route(plan, c.coverage_lane_spacing_m, c.coverage_margin_m, planner ? &*planner : nullptr);
  return c;
}

std::unique_ptr<vision::FeatureExtractor> frame_extractor(vision::Method m, int max_features) {
  switch (m) {
    case vision::Method::kMobif: {
      vision::MobifParams p;
      p.max_features = max_features;
      return std::make_unique<vision::MobifExtractor>(p);
    }
    case vision::Method::kSift: return std::make_unique<vision::SiftExtractor>(max_features);
    case vision::Method::kOrb: return std::make_unique<vision::OrbExtractor>(max_features);
    case vision::Method::kAkaze: break;
  }
  return vision::make_extractor(m);
}

}  // namespace

Mission::Mission(MissionConfig config, ports::Drive& drive, ports::Odometry& odometry, ports::Radio& radio,
                 ports::Timer& timer, ports::Camera& camera, common::Rng slam_rng)
    : config_(with_route(std::move(config))),
      drive_(drive),
      timer_(timer),
      camera_(camera),
      explorer_(config_.explore, drive, odometry, radio, timer, std::move(slam_rng)),
      extractor_(frame_extractor(config_.method, config_.frame_max_features)) {
  assert(config_.max_learned_detour_m >= 0);
  if (config_.floor_plan) planner_.emplace(*config_.floor_plan, config_.planner);
  queue_ = TargetQueue(config_.retry_moved_m);
  track_.push(Time::zero(), config_.explore.start);
  explorer_.set_observer(&relay_);
  camera_.set_frame_handler([this](const ports::CameraFrame& f) { on_frame(f); });
}

Mission::~Mission() = default;

void Mission::start() {
  phase_start_ = timer_.now();
  emit(Event::kExplore, 0, std::to_string(config_.explore.route.waypoints.size()) + " waypoints");
  explorer_.start();
  tick_timer_ = timer_.call_in(config_.explore.control_period, [this] { tick(); });
}

void Mission::emit(MissionEventType type, std::uint16_t mote, const std::string& detail) {
  relay_.on_mission_event({timer_.now(), type, mote, detail});
}

void Mission::ExplorerRelay::on_odometry(const ports::OdometryIncrement& inc) {
  mission.track_.push(inc.time, mission.pose());
  ObserverRelay::on_odometry(inc);
}

void Mission::ExplorerRelay::on_transfer(const TransferStatus& s) {
  mission.on_transfer(s);
  ObserverRelay::on_transfer(s);
}

void Mission::set_phase(MissionPhase p) {
  phase_ = p;
  phase_start_ = timer_.now();
  camera_.set_streaming(p == MissionPhase::kScan || p == MissionPhase::kRefine);
}

void Mission::command(double v, double omega) {
  const double b = config_.explore.route.wheel_base_m;
  drive_.set_wheel_speeds(v - omega * b / 2, v + omega * b / 2);
}

void Mission::tick() {
  const Time now = timer_.now();
  const bool timed_out = now - phase_start_ > config_.phase_timeout;
  switch (phase_) {
    case MissionPhase::kExplore:
      if (explorer_.driver().follower().finished()) finish_exploration("route done");
      else if (now - phase_start_ > config_.explore_timeout) finish_exploration("explore timeout");
      break;
    case MissionPhase::kTravel:
      if (timed_out || leg_bumps_ > config_.max_bumps_per_leg) {
        emit(timed_out ? Event::kTravelTimeout : Event::kTravelBlocked, target_->id,
             std::to_string(leg_bumps_) + " bumps on the way");
        if (!go_to_next_viewpoint()) give_up("could not reach a viewpoint", true);
      } else if (leg_->finished() && !mid_recovery()) {
        enter_discovery_mode();
      } else {
        replan_if_recovered();
        drive_leg();
      }
      break;
    case MissionPhase::kTransfer:
      command(0, 0);
      if (timed_out) give_up("descriptor transfer timed out");
      break;
    case MissionPhase::kScan: {
      Target& t = *target_;
      double error = common::wrap_angle(t.scan_headings[t.scan_step] - pose().theta);
      const double tolerance = config_.scan_heading_tolerance_rad;
      if (std::abs(error) < tolerance && t.scan_step + 1 < t.scan_headings.size()) {
        ++t.scan_step;
        error = common::wrap_angle(t.scan_headings[t.scan_step] - pose().theta);
      }
      if ((std::abs(error) < tolerance && t.scan_step + 1 == t.scan_headings.size()) || timed_out) {
        emit(Event::kNotSeen, t.id, "sweep of +-" + fixed(config_.scan_half_width_rad * 180 / std::numbers::pi, 0) +
                                        " deg around the estimate without the object");
        ++t.failed_sweeps;
        if (!go_to_next_viewpoint()) give_up("not visible from any viewpoint", true);
      } else {
        // The scan rate while sweeping (a constant blur), slowing down only on the last few degrees.
        const double rate = config_.scan_turn_rate_rad_s;
        command(0, std::clamp(config_.scan_turn_gain * error, -rate, rate));
      }
      break;
    }
    case MissionPhase::kApproach:
      if (timed_out) {
        emit(Event::kApproachTimeout, target_->id);
        label(false);
      } else if (!leg_->finished() || mid_recovery()) {
        replan_if_recovered();
        drive_leg();
      } else {
        // Face the object, then stop and look.
        const Pose2D cam = camera_pose(pose(), config_.camera_mount);
        const Point2D f = *target_->facing;
        const double error = common::wrap_angle(std::atan2(f.y - cam.y, f.x - cam.x) - cam.theta);
        if (std::abs(error) < config_.facing_tolerance_rad) {
          command(0, 0);
          start_refine();
        } else {
          const double rate = config_.facing_max_turn_rate_rad_s;
          command(0, std::clamp(config_.facing_turn_gain * error, -rate, rate));
        }
      }
      break;
    case MissionPhase::kRefine:
      command(0, 0);
      if (timed_out) label(!target_->refined.empty());
      break;
    case MissionPhase::kDone:
      return;
  }
  if (phase_ != MissionPhase::kDone) {
    schedule_compass_frame();
    tick_timer_ = timer_.call_in(config_.explore.control_period, [this] { tick(); });
  }
}

void Mission::finish_exploration(const std::string& why) {
  explorer_.driver().stop();
  const auto& motes = explorer_.discovery().motes();
  emit(Event::kExplored, 0, why + ", " + std::to_string(motes.size()) + " motes discovered");
  choose_target();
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
    emit(Event::kComplete, 0, std::to_string(labels_.size()) + " objects labelled");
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
    if (const auto est = explorer_.slam().mote(id)) out.push_back({id, clamped_to_bounds(*est)});
  }
  return out;
}

// Discovery Mode (PAPER.md step 3): quiet the other motes, ask the target for its appearance.
void Mission::enter_discovery_mode() {
  command(0, 0);
  Target& t = *target_;
  if (t.recogniser) {  // the cloud came with an earlier viewpoint
    start_scan();
    return;
  }
  // The other motes are quieted for the transfer only: with every block in hand from an earlier search there
  // is none, and a SLEEP would only keep the next target deaf for sleep_duration.
  int slept = 0;
  if (!explorer_.discovery().holds_all_blocks(t.id))
    for (const auto& [id, m] : explorer_.discovery().motes())
      if (id != t.id) {
        explorer_.discovery().send_sleep(id, config_.sleep_duration);
        ++slept;
      }
  set_phase(MissionPhase::kTransfer);
  emit(Event::kDiscoveryMode, t.id, "SLEEP to " + std::to_string(slept) + " motes, DESCRIPTOR_REQUEST");
  if (!explorer_.discovery().request_descriptors(t.id)) give_up("descriptor request refused (unknown block count)");
}

void Mission::on_transfer(const TransferStatus& s) {
  if (phase_ != MissionPhase::kTransfer || !target_ || s.mote_id != target_->id || !s.finished) return;
  std::vector<vision::Block> blocks;
  if (const auto* got = explorer_.discovery().blocks(s.mote_id))
    for (const auto& [sid, bytes] : *got) blocks.push_back({sid, bytes});
  vision::CloudDecode decoded = vision::cloud_from_blocks(blocks);
  emit(Event::kDescriptors, s.mote_id,
       std::to_string(s.blocks_received) + "/" + std::to_string(s.block_count) + " blocks in " +
           std::to_string(s.rounds) + " requests, " + std::to_string(decoded.rejected.size()) + " rejected");
  if (decoded.cloud.size() < config_.min_blocks) {
    give_up(blocks.empty() ? "mote silent: no descriptor arrived" : "too few valid descriptors");
    return;
  }
  if (decoded.cloud.method != config_.method) {
    const std::string theirs(vision::method_name(decoded.cloud.method)), ours(vision::method_name(config_.method));
    emit(Event::kDescriptorMethod, s.mote_id,
         "a " + theirs + " cloud: this target's frames are described with " + theirs + " instead of " + ours);
    target_->extractor = frame_extractor(decoded.cloud.method, config_.frame_max_features);
  }
  target_->cloud_size = decoded.cloud.size();
  target_->cloud = std::move(decoded.cloud);
  target_->recogniser = std::make_unique<vision::Recogniser>(target_->cloud, config_.recogniser);
  start_scan();
}

// A fused label is the mote in the map: later packets, fixes of other objects and the robot's own
// corrections go on improving it (over 20 office seeds the final map estimates of the labelled motes were
// 0.45 m off where the labels at labelling time were 0.52 m off).
std::vector<ObjectLabel> Mission::labels() const {
  std::vector<ObjectLabel> out = labels_;
  for (auto& l : out) {
    if (!l.in_map) continue;
    if (const auto est = explorer_.slam().mote(l.mote_id)) l.position = {est->mean.x(), est->mean.y()};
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
  emit(Event::kGaveUp, id, reason);
  command(0, 0);
  choose_target();
}

}  // namespace smartobj::core::robot
