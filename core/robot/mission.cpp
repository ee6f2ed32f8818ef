#include "core/robot/mission.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "core/robot/coverage_route.hpp"
#include "core/robot/mission_target.hpp"
#include "core/robot/object_sighting.hpp"
#include "core/vision/mobif.hpp"
#include "core/vision/opencv_extractors.hpp"

namespace smartobj::core::robot {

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
  auto route = coverage_route(plan, c.coverage_lane_spacing_m, c.coverage_margin_m, planner ? &*planner : nullptr);
  // The sweep's first point is wherever its lanes begin: reach it by a planned path, not straight through walls.
  if (planner && !route.empty()) {
    const Pose2D s = c.explore.start;
    if (auto lead = planner->plan({s.x, s.y}, route.front())) {
      lead->pop_back();  // the (snapped) first point itself
      route.insert(route.begin(), lead->begin(), lead->end());
    }
  }
  c.explore.route.waypoints = std::move(route);
  return c;
}

}  // namespace

// A fixed timeout that suits a room cuts a leg across a large floor short.
common::Time drive_allowance(common::Time at_least, common::Point2D from, const std::vector<common::Point2D>& path,
                             double cruise_speed_mps) {
  const double seconds = 2.0 * GridPlanner::path_length(from, path) / cruise_speed_mps;
  return std::max(at_least, common::Time::from_seconds(seconds));
}

// Frames are described with more features than a reference view (MissionConfig::frame_max_features).
std::unique_ptr<vision::FeatureExtractor> frame_extractor(vision::Method m, int max_features) {
  switch (m) {
    case vision::Method::kMobif: {
      vision::MobifConfig p;
      p.max_features = max_features;
      return std::make_unique<vision::MobifExtractor>(p);
    }
    case vision::Method::kSift: return std::make_unique<vision::SiftExtractor>(max_features);
    case vision::Method::kOrb: return std::make_unique<vision::OrbExtractor>(max_features);
    case vision::Method::kAkaze: break;
  }
  return vision::make_extractor(m);
}

Mission::Mission(MissionConfig config, ports::Drive& drive, ports::Odometry& odometry, ports::Radio& radio,
                 ports::Timer& timer, ports::Camera& camera, common::Rng slam_rng)
    : config_(with_route(std::move(config))),
      drive_(drive),
      timer_(timer),
      camera_(camera),
      explorer_(config_.explore, drive, odometry, radio, timer, std::move(slam_rng)),
      extractor_(frame_extractor(config_.method, config_.frame_max_features)),
      recovery_(StallRecoveryConfig{.wheel_base_m = config_.explore.route.wheel_base_m}) {
  assert(config_.max_learned_detour_m >= 0);
  if (config_.floor_plan) {
    planner_.emplace(*config_.floor_plan, config_.planner);
    // The exploration goes round what it bumps into, as the legs do (learn_obstacle).
    explorer_.driver().plan_round_clutter(
        *config_.floor_plan, config_.planner,
        {.ahead_m = config_.learned_obstacle_ahead_m, .size_m = config_.learned_obstacle_size_m});
  }
  queue_ = TargetQueue(config_.retry_moved_m);
  // A looping route never ends by itself: its timeout is all there is.
  const Pose2D start = config_.explore.start;
  explore_allowance_ = config_.explore.route.loop
                           ? config_.explore_timeout
                           : drive_allowance(config_.explore_timeout, {start.x, start.y},
                                             config_.explore.route.waypoints, config_.explore.route.cruise_speed_mps);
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
  // A travel or approach phase gets the allowance of the leg it starts with; replans along the way keep it.
  if (p == MissionPhase::kTravel || p == MissionPhase::kApproach) leg_allowance_ = last_leg_allowance_;
  else recovery_.cancel();  // an escape belongs to the leg it interrupted
  camera_.set_streaming(p == MissionPhase::kScan || p == MissionPhase::kRefine);
}

void Mission::command(double v, double omega) {
  const double b = config_.explore.route.wheel_base_m;
  drive_.set_wheel_speeds(v - omega * b / 2, v + omega * b / 2);
}

void Mission::tick() {
  const Time now = timer_.now();
  // The path for a stall's retrace, also while exploring, scanning or facing an object.
  recovery_.observe(explorer_.driver().odometry_estimate().pose());
  watch_localisation();
  if (wandering()) {
    wander();
    schedule_compass_frame();
    tick_timer_ = timer_.call_in(config_.explore.control_period, [this] { tick(); });
    return;
  }
  const bool driving = phase_ == MissionPhase::kTravel || phase_ == MissionPhase::kApproach;
  const bool timed_out = now - phase_start_ > (driving ? leg_allowance_ : config_.phase_timeout);
  switch (phase_) {
    case MissionPhase::kExplore:
      if (explorer_.driver().follower().finished()) finish_exploration("route done");
      else if (now - phase_start_ > explore_allowance_) finish_exploration("explore timeout");
      break;
    case MissionPhase::kTravel:
      if (timed_out || leg_bumps_ > config_.max_bumps_per_leg) {
        emit(timed_out ? Event::kTravelTimeout : Event::kTravelBlocked, target_->id,
             std::to_string(leg_bumps_) + " bumps on the way");
        if (!go_to_next_viewpoint()) search_ended("could not reach a viewpoint");
      } else if (leg_->finished() && !mid_recovery()) {
        enter_discovery_mode();
      } else {
        replan_if_recovered();
        drive_leg();
      }
      break;
    case MissionPhase::kTransfer:
      command(0, 0);
      if (timed_out) give_up_for_now(GiveUpKind::kTransfer, "descriptor transfer timed out");
      break;
    case MissionPhase::kScan: {
      Target& t = *target_;
      double error = common::wrap_angle(t.scan_headings[t.scan_step] - pose().theta);
      const double tolerance = config_.scan_heading_tolerance_rad;
      if (std::abs(error) < tolerance && t.scan_step + 1 < t.scan_headings.size()) {
        ++t.scan_step;
        error = common::wrap_angle(t.scan_headings[t.scan_step] - pose().theta);
      }
      if (((std::abs(error) < tolerance && t.scan_step + 1 == t.scan_headings.size()) || timed_out) &&
          t.scan_frames == 0) {
        // A sweep without a single frame says nothing of where the object is: the camera is out.
        emit(Event::kCameraSilent, t.id, "no camera frame arrived during the sweep");
        give_up_for_now(GiveUpKind::kCamera, "camera delivered no frame");
      } else if ((std::abs(error) < tolerance && t.scan_step + 1 == t.scan_headings.size()) || timed_out) {
        emit(Event::kNotSeen, t.id, "sweep of +-" + fixed(config_.scan_half_width_rad * 180 / std::numbers::pi, 0) +
                                        " deg around the estimate without the object");
        ++t.failed_sweeps;
        if (!go_to_next_viewpoint()) search_ended("not visible from any viewpoint");
      } else {
        // The scan rate while sweeping (a constant blur, capped by scan_max_blur_px), slowing down only on the
        // last few degrees.
        double rate = config_.scan_turn_rate_rad_s;
        if (config_.scan_max_blur_px > 0 && blur_px_per_rad_s_ > 0)
          rate = std::min(rate, config_.scan_max_blur_px / blur_px_per_rad_s_);
        command(0, std::clamp(config_.scan_turn_gain * error, -rate, rate));
      }
      break;
    }
    case MissionPhase::kApproach:
      if (timed_out) {
        emit(Event::kApproachTimeout, target_->id);
        target_->looked_closer = true;  // a second approach from where this one stuck would stick too
        end_refine();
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
      if (timed_out) end_refine();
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

}  // namespace smartobj::core::robot
