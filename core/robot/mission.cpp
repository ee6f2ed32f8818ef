#include "core/robot/mission.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/robot/coverage_route.hpp"
#include "core/robot/object_sighting.hpp"
#include "core/robot/viewpoints.hpp"
#include "core/vision/blur_psf.hpp"
#include "core/vision/cloud_block.hpp"
#include "core/vision/mobif.hpp"
#include "core/vision/opencv_extractors.hpp"

namespace smartobj::core::robot {

using common::Point2D;
using common::Pose2D;
using common::Time;

Point2D Mission::clamped_to_bounds(const slam::MoteEstimate& est) const {
  const auto& b = config_.explore.slam.bounds;
  return {std::clamp(est.mean.x(), b.min_x + 0.3, b.max_x - 0.3), std::clamp(est.mean.y(), b.min_y + 0.3, b.max_y - 0.3)};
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

// What the mission knows about the object it is after.
struct Mission::Target {
  std::uint16_t id = 0;
  std::string name;
  Point2D coarse;                      // radio-only estimate when chosen, then at each scan
  Point2D ring_centre;                 // the estimate the last viewpoint was chosen around
  int failed_sweeps = 0;               // scans that ended without the object
  std::vector<double> described_headings;  // of the frames described in this sweep (scan_frame_spacing_rad)
  std::vector<Viewpoint> viewpoints;    // tried so far
  vision::DescriptorCloud cloud;  // the recogniser keeps a pointer to it
  std::unique_ptr<vision::Recogniser> recogniser;
  // Features of the cloud's method when its manufacturer used another than the robot's own (the
  // matcher compares like with like); null otherwise.
  std::unique_ptr<vision::FeatureExtractor> extractor;
  std::size_t cloud_size = 0;
  std::vector<double> scan_headings;   // robot headings the sweep turns to, in order
  std::size_t scan_step = 0;
  std::optional<Point2D> sighting;     // where the scan saw it
  std::optional<Point2D> facing;       // what the robot turns to face before refining
  std::vector<Point2D> refined;        // stand-off detections
  std::vector<Point2D> refined_relative;  // the same in the robot frame
  Point2D sighting_relative;
  Time sighting_time, last_seen;
  int refine_frames_seen = 0;
};

namespace {

std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

// A blurred frame shows the scene around the middle of its exposure.
Time mid_exposure(const ports::CameraFrame& f) {
  return f.exposure_start + Time::ns((f.exposure_end - f.exposure_start) / Time::ns(2));
}

// p seen from a robot at `pose`: x forward, y left.
Point2D in_robot_frame(const Pose2D& pose, Point2D p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double dx = p.x - pose.x, dy = p.y - pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

std::string xy(Point2D p) { return "(" + fixed(p.x) + ", " + fixed(p.y) + ")"; }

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
  c.explore.route.waypoints = coverage_route(plan, 2.0, 0.8, planner ? &*planner : nullptr);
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
  explorer_.set_odometry_listener([this](const ports::OdometryIncrement& inc) {
    track_.push(inc.time, pose());
    if (on_odometry_) on_odometry_(inc);
  });
  explorer_.discovery().set_transfer_handler([this](const TransferStatus& s) { on_transfer(s); });
  camera_.set_frame_handler([this](const ports::CameraFrame& f) { on_frame(f); });
}

Mission::~Mission() = default;

void Mission::start() {
  phase_start_ = timer_.now();
  emit("explore", 0, std::to_string(config_.explore.route.waypoints.size()) + " waypoints");
  explorer_.start();
  tick_timer_ = timer_.call_in(config_.explore.control_period, [this] { tick(); });
}

void Mission::emit(const std::string& type, std::uint16_t mote, const std::string& detail) {
  if (on_event_) on_event_({timer_.now(), type, mote, detail});
}

void Mission::set_phase(MissionPhase p) {
  phase_ = p;
  phase_start_ = timer_.now();
  camera_.set_streaming(p == MissionPhase::kScan || p == MissionPhase::kRefine);
}

void Mission::schedule_compass_frame() {
  if (!config_.floor_compass || phase_ == MissionPhase::kDone || phase_ == MissionPhase::kScan ||
      phase_ == MissionPhase::kRefine)
    return;
  if (timer_.now() >= next_compass_frame_) camera_.set_streaming(true);
}

void Mission::read_compass(const ports::CameraFrame& frame) {
  if (phase_ != MissionPhase::kScan && phase_ != MissionPhase::kRefine) {
    camera_.set_streaming(false);  // one frame per compass_period outside the camera's own phases
    next_compass_frame_ = timer_.now() + config_.compass_period;
  }
  if (std::abs(track_.yaw_rate(frame.exposure_start, frame.exposure_end)) > config_.compass_max_yaw_rate) return;
  const CameraMount2D& m = config_.camera_mount;
  const auto reading = vision::read_floor_compass(frame.image, frame.intrinsics, {m.x_m, m.y_m, m.z_m, m.yaw_rad, m.pitch_rad},
                                                  config_.compass);
  if (!reading) return;
  // The grid gives the heading modulo 90 degrees: the value nearest the estimate at mid-exposure, carried to
  // the latest pose by the turn the track has seen since.
  const Pose2D at = track_.at(mid_exposure(frame));
  const double seen = at.theta + vision::wrap_quarter_turn(config_.floor_grid_angle_rad - reading->grid_in_robot_rad - at.theta);
  slam::HeadingFix fix;
  fix.time = timer_.now();
  fix.heading_rad = common::wrap_angle(seen + common::wrap_angle(track_.at(timer_.now()).theta - at.theta));
  fix.sigma_rad = reading->sigma_rad;
  explorer_.observe_heading_fix(fix);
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
        emit(timed_out ? "travel_timeout" : "travel_blocked", target_->id,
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
      if (std::abs(error) < 0.05 && t.scan_step + 1 < t.scan_headings.size()) {
        ++t.scan_step;
        error = common::wrap_angle(t.scan_headings[t.scan_step] - pose().theta);
      }
      if ((std::abs(error) < 0.05 && t.scan_step + 1 == t.scan_headings.size()) || timed_out) {
        emit("not_seen", t.id, "sweep of +-" + fixed(config_.scan_half_width_rad * 180 / std::numbers::pi, 0) +
                                   " deg around the estimate without the object");
        ++t.failed_sweeps;
        if (!go_to_next_viewpoint()) {
          exclude_searched_place(t);
          give_up("not visible from any viewpoint", true);
        }
      } else {
        // The scan rate while sweeping (a constant blur), slowing down only on the last few degrees.
        const double rate = config_.scan_turn_rate_rad_s;
        command(0, std::clamp(3.0 * error, -rate, rate));
      }
      break;
    }
    case MissionPhase::kApproach:
      if (timed_out) {
        emit("approach_timeout", target_->id);
        label(false);
      } else if (!leg_->finished() || mid_recovery()) {
        replan_if_recovered();
        drive_leg();
      } else {
        // Face the object, then stop and look.
        const Pose2D cam = camera_pose(pose(), config_.camera_mount);
        const Point2D f = *target_->facing;
        const double error = common::wrap_angle(std::atan2(f.y - cam.y, f.x - cam.x) - cam.theta);
        if (std::abs(error) < 0.04) {
          command(0, 0);
          start_refine();
        } else {
          command(0, std::clamp(2.0 * error, -0.6, 0.6));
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
  emit("explored", 0, why + ", " + std::to_string(motes.size()) + " motes discovered");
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
      if (!labelled) emit("not_found", 0, name);
    }
    command(0, 0);
    set_phase(MissionPhase::kDone);
    emit("mission_complete", 0, std::to_string(labels_.size()) + " objects labelled");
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
    emit("retry", best,
         "its estimate moved " + fixed(std::hypot(best_estimate.x - before->x, best_estimate.y - before->y)) +
             " m since the search at " + xy(*before));
  else if (next->retry)
    emit("retry", best, "no viewpoint was reached before; from " + xy({here.x, here.y}) + " now");
  emit("target_chosen", target_->id, target_->name + " near " + xy(best_estimate));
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

// The next viewpoint (core/robot/viewpoints.hpp) around the estimate the search started from.
bool Mission::go_to_next_viewpoint() {
  Target& t = *target_;
  if (static_cast<int>(t.viewpoints.size()) >= config_.viewpoints) return false;
  const Pose2D here = pose();
  auto next = next_viewpoint(planner_ ? &*planner_ : nullptr, {here.x, here.y}, t.coarse, config_.search_radius_m,
                             t.viewpoints);
  if (!next) return false;
  t.ring_centre = t.coarse;
  probe_ = {};
  leg_goal_ = next->at;
  emit("travel", t.id, "viewpoint " + std::to_string(t.viewpoints.size() + 1) + " at " + xy(next->at));
  start_leg(next->path);
  t.viewpoints.push_back(std::move(*next));
  leg_bumps_ = 0;
  set_phase(MissionPhase::kTravel);
  return true;
}

void Mission::replan_if_recovered() {
  if (!replan_pending_ || recovery_.recovering()) return;
  replan_pending_ = false;
  if (leg_goal_) drive_to(*leg_goal_);
}

bool Mission::drive_to(Point2D goal) {
  leg_goal_ = goal;
  std::vector<Point2D> path{goal};
  if (planner_) {
    const Pose2D here = steering_pose();
    auto planned = planner_->plan({here.x, here.y}, goal);
    if (!planned) return false;
    path = std::move(*planned);
  }
  start_leg(std::move(path));
  return true;
}

// A leg is the exploration route's follower settings on a new, open path.
void Mission::start_leg(std::vector<Point2D> path) {
  WaypointFollowerConfig leg = config_.explore.route;
  leg.waypoints = std::move(path);
  leg.loop = false;
  leg_.emplace(std::move(leg));
}

void Mission::drive_leg() {
  WheelSpeeds w = leg_->update(steering_pose());
  const int before = recovery_.recoveries();
  // A stall shows in the odometry (StallRecovery), not necessarily in the SLAM pose the leg steers by.
  const Pose2D odometry = explorer_.driver().odometry_estimate().pose();
  if (const auto r = recovery_.override_command(timer_.now(), odometry, w)) w = *r;
  drive_.set_wheel_speeds(w.left_mps, w.right_mps);
  if (recovery_.recoveries() != before) learn_obstacle();
}

// Bump-and-recover with memory: what stopped the robot (clutter the floor plan does not show, or a wall
// where drift put it) becomes a small obstacle just ahead of where it stalled, and the leg is replanned
// around it once the recovery manoeuvre is over. Without a floor plan the leg is simply kept. With
// max_learned_detour_m, an obstacle that would close a passage the plan shows open is not kept (mission_config.hpp).
void Mission::learn_obstacle() {
  if (!planner_ || !leg_goal_) return;
  // In the frame this leg is planned and steered in. A box learned while a passage probe is shifting the
  // steering stays put when the next leg starts unshifted: up to 0.45 m from where the pose says the stall
  // was, which is within the pose's own error here.
  const Pose2D p = steering_pose();
  const double ahead = config_.planner.clearance_m + 0.1;
  FloorPlan plan = planner_->floor_plan();
  plan.boxes.push_back({{p.x + ahead * std::cos(p.theta), p.y + ahead * std::sin(p.theta), p.theta}, 0.3, 0.3});
  GridPlanner learned(plan, config_.planner);
  ++leg_bumps_;
  replan_pending_ = true;
  const std::uint16_t id = target_ ? target_->id : 0;
  // At most PassageProbe::kShifts such stalls per target (each new leg starts its shifts again from the
  // first): a pose too far off for them to help (a metre, some seeds) would otherwise spend every viewpoint's
  // stalls on the same opening. Past them, stalls are learned as before.
  if (config_.max_learned_detour_m > 0 && target_probes_ < PassageProbe::kShifts) {
    const double detour = added_path_length(*planner_, learned, {p.x, p.y}, *leg_goal_);
    if (detour > config_.max_learned_detour_m) {
      probe_.on_stall(p, *planner_);
      ++target_probes_;
      emit("bump", id, "at " + xy({p.x, p.y}) + ", not learned: it would close a passage (" +
                           (std::isfinite(detour) ? fixed(detour) + " m detour" : std::string("no path")) +
                           "); steering shifted by " + xy(probe_.offset()));
      return;
    }
  }
  planner_.emplace(std::move(learned));
  emit("bump", id, "obstacle learned at " + xy({p.x, p.y}));
}

Pose2D Mission::steering_pose() const { return probe_.steering(pose()); }

// A leg that "finished" while the robot was backing off a stall, or before the replan that follows one, ended
// where the manoeuvre (or a new probe shift) put the steering pose, not at its goal.
bool Mission::mid_recovery() const { return replan_pending_ || recovery_.recovering(); }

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
  emit("discovery_mode", t.id, "SLEEP to " + std::to_string(slept) + " motes, DESCRIPTOR_REQUEST");
  if (!explorer_.discovery().request_descriptors(t.id)) give_up("descriptor request refused (unknown block count)");
}

void Mission::on_transfer(const TransferStatus& s) {
  if (phase_ != MissionPhase::kTransfer || !target_ || s.mote_id != target_->id || !s.finished) return;
  std::vector<vision::Block> blocks;
  if (const auto* got = explorer_.discovery().blocks(s.mote_id))
    for (const auto& [sid, bytes] : *got) blocks.push_back({sid, bytes});
  vision::CloudDecode decoded = vision::cloud_from_blocks(blocks);
  emit("descriptors", s.mote_id,
       std::to_string(s.blocks_received) + "/" + std::to_string(s.block_count) + " blocks in " +
           std::to_string(s.rounds) + " requests, " + std::to_string(decoded.rejected.size()) + " rejected");
  if (decoded.cloud.size() < config_.min_blocks) {
    give_up(blocks.empty() ? "mote silent: no descriptor arrived" : "too few valid descriptors");
    return;
  }
  if (decoded.cloud.method != config_.method) {
    const std::string theirs(vision::method_name(decoded.cloud.method)), ours(vision::method_name(config_.method));
    emit("descriptor_method", s.mote_id, "a " + theirs + " cloud: this target's frames are described with " + theirs +
                                             " instead of " + ours);
    target_->extractor = frame_extractor(decoded.cloud.method, config_.frame_max_features);
  }
  target_->cloud_size = decoded.cloud.size();
  target_->cloud = std::move(decoded.cloud);
  target_->recogniser = std::make_unique<vision::Recogniser>(target_->cloud, config_.recogniser);
  start_scan();
}

void Mission::start_scan() {
  Target& t = *target_;
  // Face the radio estimate (the object is most likely there), sweep left, then right across it: about
  // the estimate's uncertainty seen from the search radius. Sweeping both ways also cancels most of a
  // wheel-base calibration error, which a full turn on the spot adds to the heading each time.
  // Aim at the radio estimate as it is now: travelling here brought the robot near the mote, whose
  // packets from close by sharpened it. This is the coarse position the camera search works from.
  if (const auto est = explorer_.slam().mote(t.id)) t.coarse = clamped_to_bounds(*est);
  const Pose2D here = pose();
  const double facing = common::wrap_angle(std::atan2(t.coarse.y - here.y, t.coarse.x - here.x) - config_.camera_mount.yaw_rad);
  const double half = config_.scan_half_width_rad;
  // Each step under 180 degrees, so turning the short way to it is turning the intended way.
  t.scan_headings = {facing, common::wrap_angle(facing + half), facing, common::wrap_angle(facing - half)};
  t.scan_step = 0;
  t.described_headings.clear();
  set_phase(MissionPhase::kScan);
  emit("scan", t.id, std::to_string(t.cloud_size) + " descriptors");
}

bool Mission::new_scan_heading(double heading) {
  std::vector<double>& seen = target_->described_headings;
  if (config_.scan_frame_spacing_rad > 0.0)
    for (const double h : seen)
      if (std::abs(common::wrap_angle(heading - h)) < config_.scan_frame_spacing_rad) return false;
  seen.push_back(heading);
  return true;
}

void Mission::on_frame(const ports::CameraFrame& frame) {
  if (config_.floor_compass) read_compass(frame);
  if (!target_ || !target_->recogniser) return;
  if (phase_ != MissionPhase::kScan && phase_ != MissionPhase::kRefine) return;
  if (frame.exposure_start < phase_start_) return;  // exposed before this phase began
  if (phase_ == MissionPhase::kRefine && frame.exposure_start < phase_start_ + config_.settle_time) return;
  if (phase_ == MissionPhase::kScan && !new_scan_heading(track_.at(mid_exposure(frame)).theta)) return;
  const double exposure_s = (frame.exposure_end - frame.exposure_start).seconds();
  const double yaw_rate = track_.yaw_rate(frame.exposure_start, frame.exposure_end);
  const vision::BlurPrior prior = vision::blur_prior_from_motion(frame.intrinsics, exposure_s, yaw_rate);
  const vision::FeatureExtractor& extractor = target_->extractor ? *target_->extractor : *extractor_;
  const vision::Recognition r = target_->recogniser->recognise(frame, extractor, &prior);
  ++frames_described_;
  if (on_recognition_) on_recognition_(frame, r, target_->id);
  const bool seen = plausible_sighting(r, frame.intrinsics);
  if (r.present && !seen) emit("implausible", target_->id, std::to_string(r.inliers) + " inliers, " + fixed(r.distance_m) + " m");
  if (phase_ == MissionPhase::kScan) {
    if (seen) on_sighting(frame, r);
    return;
  }
  ++target_->refine_frames_seen;
  const Pose2D at = track_.at(mid_exposure(frame));
  if (seen) {
    const Point2D p = sighted_position(at, config_.camera_mount, r, frame.intrinsics);
    target_->refined.push_back(p);
    target_->refined_relative.push_back(in_robot_frame(at, p));
    target_->last_seen = mid_exposure(frame);
  }
  if (static_cast<int>(target_->refined.size()) >= config_.refine_frames) label(true);
  else if (target_->refine_frames_seen >= config_.refine_attempts) label(!target_->refined.empty());
}

void Mission::on_sighting(const ports::CameraFrame& frame, const vision::Recognition& r) {
  Target& t = *target_;
  const Pose2D at = track_.at(mid_exposure(frame));
  const Point2D seen = sighted_position(at, config_.camera_mount, r, frame.intrinsics);
  t.sighting = seen;
  t.sighting_relative = in_robot_frame(at, seen);
  t.sighting_time = mid_exposure(frame);
  t.facing = seen;
  emit("sighted", t.id, "at " + xy(seen) + ", " + std::to_string(r.inliers) + " inliers, " + fixed(r.distance_m) + " m");
  // Stand off on the line from the object to the robot.
  const Pose2D here = pose();
  const double d = std::hypot(here.x - seen.x, here.y - seen.y);
  Point2D goal{here.x, here.y};
  if (d > 1e-6) {
    goal = {seen.x + (here.x - seen.x) / d * config_.standoff_m, seen.y + (here.y - seen.y) / d * config_.standoff_m};
  }
  if (planner_ && !planner_->free(goal)) {
    if (const auto free = planner_->nearest_free(goal, 1.0)) goal = *free;
    else goal = {here.x, here.y};
  }
  probe_ = {};
  if (!drive_to(goal)) drive_to({here.x, here.y});
  set_phase(MissionPhase::kApproach);
  emit("approach", t.id, "to " + xy(goal));
}

void Mission::start_refine() {
  target_->refined.clear();
  target_->refined_relative.clear();
  target_->refine_frames_seen = 0;
  set_phase(MissionPhase::kRefine);
}

void Mission::label(bool refined) {
  Target& t = *target_;
  ObjectLabel l;
  l.mote_id = t.id;
  l.name = t.name;
  l.coarse = t.coarse;
  l.time = timer_.now();
  l.refined = refined && !t.refined.empty();
  if (l.refined) {
    const double n = static_cast<double>(t.refined.size());
    for (std::size_t i = 0; i < t.refined.size(); ++i) {
      l.position.x += t.refined[i].x / n;
      l.position.y += t.refined[i].y / n;
      l.relative.x += t.refined_relative[i].x / n;
      l.relative.y += t.refined_relative[i].y / n;
    }
    l.detections = static_cast<int>(t.refined.size());
    l.seen_at = t.last_seen;
  } else {
    l.position = *t.sighting;
    l.relative = t.sighting_relative;
    l.seen_at = t.sighting_time;
    l.detections = 1;
  }
  if (config_.localisation == Localisation::kSlam && config_.fuse_camera_fixes && l.refined) {
    // Camera observations fused into the SLAM filter (the paper's future work): the fix ties the mote to
    // the robot, corrects both, and the label is the fused estimate. The robot has stood still since the
    // frames, so the fix holds for its current pose.
    slam::CameraFix fix;
    fix.time = timer_.now();
    fix.mote_id = t.id;
    fix.range_m = std::hypot(l.relative.x, l.relative.y);
    fix.bearing_rad = std::atan2(l.relative.y, l.relative.x);
    fix.sigma_range_m = std::max(0.05, config_.camera_range_sigma_fraction * fix.range_m);
    fix.sigma_bearing_rad = config_.camera_bearing_sigma_rad;
    if (explorer_.observe_camera_fix(fix)) {
      const auto est = explorer_.slam().mote(t.id);
      l.position = {est->mean.x(), est->mean.y()};
      l.in_map = true;
    }
  }
  labels_.push_back(l);
  queue_.done(t.id);
  emit("labelled", t.id, t.name + " at " + xy(l.position) + (l.refined ? "" : " (scan sighting only)"));
  command(0, 0);
  choose_target();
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
  if (!(config_.not_seen_radius_m > 0.0) || t.failed_sweeps < 2) return;
  slam::MoteExclusion e;
  e.time = timer_.now();
  e.mote_id = t.id;
  e.x_m = t.ring_centre.x;
  e.y_m = t.ring_centre.y;
  e.radius_m = config_.not_seen_radius_m;
  explorer_.observe_exclusion(e);
  emit("excluded", t.id, "not within " + fixed(e.radius_m) + " m of " + xy(t.ring_centre) + " after " +
                             std::to_string(t.failed_sweeps) + " sweeps");
}

void Mission::give_up(const std::string& reason, bool search_failed) {
  const std::uint16_t id = target_ ? target_->id : 0;
  if (target_ && search_failed && target_->failed_sweeps == 0) queue_.unreached(id);
  else if (target_ && search_failed) queue_.search_failed(id, target_->ring_centre);
  else if (target_) queue_.done(id);
  emit("gave_up", id, reason);
  command(0, 0);
  choose_target();
}

}  // namespace smartobj::core::robot
