// The mission's camera: the scan sweep around the radio estimate, recognition of its frames, the approach
// to a stand-off, the refining frames and the label; and the floor compass on every frame.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/robot/mission.hpp"
#include "core/robot/mission_target.hpp"
#include "core/robot/object_sighting.hpp"
#include "core/vision/blur_psf.hpp"

namespace smartobj::core::robot {

namespace {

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

// A look from nearer keeps the sighted object's box this fraction of the frame's height inside its top and
// bottom edges, and no wider than this fraction of the frame (plausible_sighting refuses boxes over 0.6).
constexpr double kFramingMargin = 0.1;
constexpr double kFramingMaxWidth = 0.5;

}  // namespace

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
  const auto reading = [&] {
    const common::WorkScope scope(explorer_.work_meter(), common::CoreWork::kFloorCompass);
    return vision::read_floor_compass(frame.pixels(), frame.intrinsics, {m.x_m, m.y_m, m.z_m, m.yaw_rad, m.pitch_rad},
                                      config_.compass);
  }();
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
  t.scan_frames = 0;
  t.described_headings.clear();
  t.looked_closer = false;
  set_phase(MissionPhase::kScan);
  emit(Event::kScan, t.id, std::to_string(t.cloud_size) + " descriptors");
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
  blur_px_per_rad_s_ = frame.intrinsics.fx * (frame.exposure_end - frame.exposure_start).seconds();
  if (config_.floor_compass) read_compass(frame);
  if (wandering()) return;  // an object sighted from a wrong pose would be placed wrong
  if (target_ && phase_ == MissionPhase::kScan && frame.exposure_start >= phase_start_) ++target_->scan_frames;
  if (!target_ || !target_->recogniser) return;
  if (phase_ != MissionPhase::kScan && phase_ != MissionPhase::kRefine) return;
  if (frame.exposure_start < phase_start_) return;  // exposed before this phase began
  if (phase_ == MissionPhase::kRefine && frame.exposure_start < phase_start_ + config_.settle_time) return;
  if (phase_ == MissionPhase::kScan && !new_scan_heading(track_.at(mid_exposure(frame)).theta)) return;
  const double exposure_s = (frame.exposure_end - frame.exposure_start).seconds();
  const double yaw_rate = track_.yaw_rate(frame.exposure_start, frame.exposure_end);
  const vision::BlurPrior prior = vision::blur_prior_from_motion(frame.intrinsics, exposure_s, yaw_rate);
  const vision::FeatureExtractor& extractor = target_->extractor ? *target_->extractor : *extractor_;
  // Extraction and matching apart (Recogniser::recognise(frame, ...) does both), so the host can time each.
  common::WorkMeter* meter = explorer_.work_meter();
  const vision::FeatureSet features = [&] {
    const common::WorkScope scope(meter, common::CoreWork::kFeatureExtraction);
    return extractor.extract(frame.pixels(), cv::Mat(), &prior);
  }();
  const vision::Recognition r = [&] {
    const common::WorkScope scope(meter, common::CoreWork::kMatching);
    return target_->recogniser->recognise(features, frame.intrinsics);
  }();
  ++frames_described_;
  relay_.on_recognition(frame, r, target_->id);
  const Pose2D at = track_.at(mid_exposure(frame));
  const bool plausible = plausible_sighting(r, frame.intrinsics);
  const Point2D p = sighted_position(at, config_.camera_mount, r, frame.intrinsics);
  const bool seen =
      plausible && (!planner_ || in_sight_on_plan(*planner_, at, camera_pose(at, config_.camera_mount), p,
                                                  config_.sighting_depth_slack));
  if (r.present && !seen)
    emit(Event::kImplausible, target_->id,
         std::to_string(r.inliers) + " inliers, " + fixed(r.distance_m) + " m" +
             (plausible ? ", at " + xy(p) + ": behind a wall or outside the plan's bounds" : ""));
  if (phase_ == MissionPhase::kScan) {
    if (seen) on_sighting(r, frame.intrinsics, at, p, mid_exposure(frame));
    return;
  }
  ++target_->refine_frames_seen;
  if (seen) {
    target_->refined.push_back(p);
    target_->refined_relative.push_back(in_robot_frame(at, p));
    target_->last_seen = mid_exposure(frame);
  }
  if (static_cast<int>(target_->refined.size()) >= config_.refine_frames) label(true);
  else if (target_->refine_frames_seen >= config_.refine_attempts) end_refine();
}

void Mission::on_sighting(const vision::Recognition& r, const ports::CameraIntrinsics& k, const Pose2D& at,
                          Point2D seen, Time time) {
  Target& t = *target_;
  t.sighting = seen;
  t.sighting_relative = in_robot_frame(at, seen);
  const Pose2D cam = camera_pose(at, config_.camera_mount);
  t.nearest_framed_m = config_.camera_mount.x_m +
                       nearest_framed_distance(r, k, config_.camera_mount, std::hypot(seen.x - cam.x, seen.y - cam.y),
                                               kFramingMargin, kFramingMaxWidth);
  t.sighting_time = time;
  t.facing = seen;
  emit(Event::kSighted, t.id,
       "at " + xy(seen) + ", " + std::to_string(r.inliers) + " inliers, " + fixed(r.distance_m) + " m");
  approach(config_.standoff_m);
}

void Mission::approach(double distance) {
  Target& t = *target_;
  // Stand off on the line from the object to the robot.
  const Point2D seen = *t.sighting;
  const Pose2D here = pose();
  const double d = std::hypot(here.x - seen.x, here.y - seen.y);
  Point2D goal{here.x, here.y};
  if (d > 1e-6) goal = {seen.x + (here.x - seen.x) / d * distance, seen.y + (here.y - seen.y) / d * distance};
  if (planner_ && !planner_->free(goal)) {
    if (const auto free = planner_->nearest_free(goal, config_.standoff_free_search_m)) goal = *free;
    else goal = {here.x, here.y};
  }
  probe_ = {};
  t.refine_frames_seen = 0;
  if (!drive_to(goal)) drive_to({here.x, here.y});
  set_phase(MissionPhase::kApproach);
  emit(Event::kApproach, t.id, "to " + xy(goal));
}

void Mission::start_refine() {
  target_->refined.clear();
  target_->refined_relative.clear();
  target_->refine_frames_seen = 0;
  set_phase(MissionPhase::kRefine);
}

void Mission::end_refine() {
  Target& t = *target_;
  if (!t.refined.empty()) {
    label(true);
    return;
  }
  const Pose2D here = pose();
  const double d = std::hypot(here.x - t.sighting->x, here.y - t.sighting->y);
  const double nearer = std::max(config_.standoff_near_m, t.nearest_framed_m);
  if (config_.standoff_near_m > 0 && !t.looked_closer && d > nearer + config_.standoff_near_step_m) {
    t.looked_closer = true;
    emit(Event::kCloserLook, t.id, "none of " + std::to_string(t.refine_frames_seen) +
                                       " still frames recognised it; looking from " + fixed(nearer) + " m");
    approach(nearer);
    return;
  }
  const Point2D seen = *t.sighting;
  const bool agreed = std::any_of(t.unconfirmed.begin(), t.unconfirmed.end(), [&](Point2D p) {
    return std::hypot(p.x - seen.x, p.y - seen.y) <= config_.sighting_agreement_m;
  });
  if (agreed) {
    label(false);
    return;
  }
  emit(Event::kUnconfirmed, t.id, "sighted at " + xy(seen) + ", not recognised in a still frame");
  if (config_.label_unconfirmed) {
    label(false);
    return;
  }
  t.unconfirmed.push_back(seen);
  if (!go_to_next_viewpoint()) search_ended("no viewpoint left");
}

void Mission::search_ended(const std::string& reason) {
  if (target_ && !target_->unconfirmed.empty()) label(false);  // from the last sighting (Target::sighting)
  else give_up(reason, true);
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
  if (config_.localisation == Localisation::kSlam && config_.fuse_camera && l.refined) {
    // Camera observations fused into the SLAM filter (the paper's future work): the fix ties the mote to
    // the robot and corrects both; with label_from_map the label is the fused estimate (mission_config.hpp).
    // The robot has stood still since the frames, so the fix holds for its current pose.
    slam::CameraFix fix;
    fix.time = timer_.now();
    fix.mote_id = t.id;
    fix.range_m = std::hypot(l.relative.x, l.relative.y);
    fix.bearing_rad = std::atan2(l.relative.y, l.relative.x);
    fix.sigma_range_m = std::max(config_.camera_range_sigma_min_m, config_.camera_range_sigma_fraction * fix.range_m);
    fix.sigma_bearing_rad = config_.camera_bearing_sigma_rad;
    if (explorer_.observe_camera_fix(fix) && config_.label_from_map) {
      const auto est = explorer_.slam().mote(t.id);
      l.position = {est->mean.x(), est->mean.y()};
      l.in_map = true;
    }
  }
  labels_.push_back(l);
  queue_.done(t.id);
  emit(Event::kLabelled, t.id, t.name + " at " + xy(l.position) + (l.refined ? "" : " (scan sighting only)"));
  command(0, 0);
  choose_target();
}

}  // namespace smartobj::core::robot
