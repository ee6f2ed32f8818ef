#pragma once
// What the mission is told at boot: how to explore, what to look for, where its camera sits and how
// patient to be in each phase. Everything here is the robot's own knowledge, never the world's truth.
#include <optional>
#include <string>
#include <vector>

#include "core/common/config_fields.hpp"
#include "core/common/time.hpp"
#include "core/robot/explorer.hpp"
#include "core/robot/floor_plan.hpp"
#include "core/robot/grid_planner.hpp"
#include "core/robot/localisation.hpp"
#include "core/vision/features.hpp"
#include "core/vision/floor_compass.hpp"
#include "core/vision/recogniser.hpp"

namespace smartobj::core::robot {

// The camera's place on the robot: where it is over the floor, where it looks, and its tilt (negative
// down), which turns an image point and its depth into a floor position.
struct CameraMount2D {
  double x_m = 0.15, y_m = 0.0, yaw_rad = 0.0;
  double pitch_rad = 0.0;
  double z_m = 1.0;  // height above the floor (the floor compass projects through it)
};

struct MissionConfig {
  ExplorerConfig explore;  // an empty route means: explore by a coverage pattern over slam.bounds
  std::vector<std::string> targets;  // wanted mote names ("find the mug"); empty = every mote discovered
  std::optional<FloorPlan> floor_plan;  // walls and furniture: grid A*; absent = straight legs, bump-and-recover
  GridPlannerConfig planner;
  CameraMount2D camera_mount;
  Localisation localisation = Localisation::kSlam;
  // With kSlam: fuse each refined camera fix into the SLAM map; with label_from_map too, the label is the
  // fused mote estimate as the map has it at the end, else the camera's fix placed at the robot's pose
  // (better by 0.020 m [0.009, 0.031] over 20 office seeds and 0.011 m over 20 generated buildings: the
  // fused estimate leans on the radio estimate more than its error warrants).
  bool fuse_camera = true;
  bool label_from_map = false;
  // The camera fix's noise for that fusion: the recogniser's distance comes from the apparent size (about
  // 15 % at 1-2 m, bench/mission), its bearing from pixels plus the mount's calibration.
  double camera_range_sigma_fraction = 0.15;
  double camera_bearing_sigma_rad = 0.03;
  // The floor compass (core/vision/floor_compass.hpp): a frame every compass_period in every phase (every frame
  // while scanning and refining), whose floor grid gives the heading modulo 90 degrees; the grid's lines run at
  // floor_grid_angle_rad in the map frame. Frames taken while turning faster than compass_max_yaw_rate are
  // not read (their lines are smeared). Off: the heading comes from odometry and ranges only.
  bool floor_compass = true;
  double floor_grid_angle_rad = 0.0;
  common::Time compass_period = common::Time::s(1);
  double compass_max_yaw_rate = 0.3;
  vision::FloorCompassConfig compass;
  // Each at least; exploration (unless its route loops) and a travel or approach leg also get twice their path
  // at cruise speed.
  common::Time explore_timeout = common::Time::s(400);
  common::Time phase_timeout = common::Time::s(90);  // travel, transfer, scan and approach each
  // While SLAM has the robot lost (travelling, scanning or approaching), the robot wanders instead of going on
  // with a leg planned from the wrong pose: straight at lost_wander_speed_mps, and after each stall's escape a
  // turn on the spot of lost_wander_turn_rad (alternating sides). Why: the pose search learns only from packets
  // heard from new places (a robot pressed against a wall by its old leg hears none), and a scan or a leg that
  // fails while lost says nothing of the target. 0: go on with the leg as before.
  double lost_wander_speed_mps = 0.3;
  double lost_wander_turn_rad = 2.0;
  common::Time sleep = common::Time::s(15);  // SLEEP to the other motes in Discovery Mode
  double search_radius_m = 1.5;     // scan from this far from the mote's radio estimate
  double standoff_m = 1.5;          // look at the recognised object from this far
  // When no still frame from the stand-off recognises the object (small, or half hidden from there), it is
  // looked at once more from this far, on the same line. 0: no second look.
  double standoff_near_m = 0.8;
  // A sweep frame is moving and blurred: a sighting no still frame confirms (even from standoff_near_m) is
  // kept, and the target's next viewpoints are tried, for a still view or a second sweep sighting within
  // sighting_agreement_m of it (the label is then that later sighting); only when they are used up is the
  // label the last sighting. Why: a cloud that matched a neighbouring object in one sweep frame gave a false
  // label. Unconfirmed sightings do not count as failed sweeps (not_seen_radius_m). true: label from the first
  // unconfirmed sighting at once (with standoff_near_m 0 too, the labelling of before).
  bool label_unconfirmed = false;
  double sighting_agreement_m = 0.5;
  double scan_turn_rate_rad_s = 0.6981317007977318;  // 40 deg/s
  // ...and no faster than smears a frame by this many pixels, by the last frame's exposure and focal length
  // (blur = fx * exposure * rate). Why: in dim light the auto exposure lengthens the exposure (8 -> 20 ms), and at
  // 40 deg/s small objects were smeared past recognition (measured in generated dim buildings: the phone, 26 px
  // wide from 1.5 m, was recognised in 3 of 10 runs). A lit frame with the default camera (640 px, 90 degrees,
  // 8 ms) has 1.8 px at 40 deg/s, under the limit; a longer lens, more pixels or a longer exposure slows lit
  // sweeps too. 0: no limit.
  double scan_max_blur_px = 2.0;
  double scan_half_width_rad = 1.9198621771937625;  // sweep +-110 degrees around the radio estimate's direction
  // A scan frame is described only if the robot's heading differs by at least this from that of every frame
  // already described in the same sweep. The sweep turns back across the estimate's direction to reach its
  // other side, and a frame of a heading already looked at, from the same place, repeats what was seen. 0 =
  // every frame.
  double scan_frame_spacing_rad = 0.08726646259971647;  // 5 degrees
  int viewpoints = 4;               // scan positions per target before giving up
  // A target whose camera search failed is searched once more when every other target is done, if its radio
  // estimate has moved at least this far from where the failed search looked: a particle filter that
  // converged on the wrong place keeps hearing the mote while the robot visits the others, and the estimate
  // the robot first went to can be metres off. A target none of whose viewpoints could be reached is tried
  // once more then too, whatever its estimate does (TargetQueue::unreached). 0 = never retry.
  double retry_moved_m = 1.0;
  // A search that ended on failed sweeps from at least two viewpoints tells SLAM the mote is not within this
  // distance of the estimate the viewpoints were chosen around (RangeOnlySlam::exclude). A mote that converged
  // on the wrong place is then initialised again elsewhere, and its estimate moves far enough for the retry
  // above. 0 = never.
  double not_seen_radius_m = 1.0;
  // Stalls on the way to one viewpoint before trying the next: past a few, dead reckoning has drifted so
  // far that the plan no longer matches the walls, and pushing on only adds drift.
  int max_bumps_per_leg = 4;
  // A stall's obstacle is not learned when it would lengthen the path to the leg's goal by more than this,
  // or cut the goal off: it would close a passage the floor plan shows open (a door, the gap between two
  // desks), and there a stall means the pose is off by a few decimetres, not that the passage is shut. The
  // robot then tries the passage again (the stall still counts against max_bumps_per_leg). 0 = always learn; >= 0.
  double max_learned_detour_m = 5.0;
  // A sighting behind an opaque wall of the floor plan, or outside the plan's bounds, is refused: the
  // recogniser's depth from apparent size was wrong (a box by an outer wall can read at twice its
  // distance). That depth is about 15 % off and objects stand against walls, so the check is made on the
  // point brought this fraction of its range nearer the camera: only a sighting clearly behind a wall is
  // refused. 0 = the sighted point itself.
  double sighting_depth_slack = 0.35;
  int refine_frames = 3;            // detections averaged at the stand-off
  int refine_attempts = 10;         // frames tried there before settling for what was seen
  common::Time settle_time = common::Time::ms(600);  // after stopping, before trusting still frames
  std::size_t min_blocks = 8;       // fewer descriptors than this cannot be recognised reliably
  vision::Method method = vision::Method::kMobif;
  // Features kept per camera frame. A whole office frame is mostly floor, walls and furniture: with the
  // reference-view default (500) the strongest responses are clutter and a small object loses its few.
  int frame_max_features = 1500;
  vision::RecogniserConfig recogniser;
  // The phases' steering and geometry (Mission::tick and its helpers), each a constant of the mission's own.
  // A mote estimate outside slam.bounds is pulled back this far inside them [m].
  double estimate_bounds_margin_m = 0.3;
  // Lane spacing of the coverage route made when the scenario gives no route [m].
  double coverage_lane_spacing_m = 2.0;
  // That coverage route's inset from the floor plan's bounds [m].
  double coverage_margin_m = 0.8;
  // A sweep's heading counts as reached within this [rad].
  double scan_heading_tolerance_rad = 0.05;
  // Sweep turn rate per radian still to turn, up to scan_turn_rate_rad_s [1/s].
  double scan_turn_gain = 3.0;
  // At the stand-off, the camera faces the object within this [rad].
  double facing_tolerance_rad = 0.04;
  // Turn rate per radian of bearing error while turning to face the object [1/s].
  double facing_turn_gain = 2.0;
  // Turn-rate limit while turning to face the object [rad/s].
  double facing_max_turn_rate_rad_s = 0.6;
  // A stand-off goal inside an obstacle moves to the nearest free point within this [m].
  double standoff_free_search_m = 1.0;
  // The second look (standoff_near_m) is taken only if it brings the robot at least this much nearer [m].
  double standoff_near_step_m = 0.2;
  // Floor of a camera fix's range sigma, however near the object [m].
  double camera_range_sigma_min_m = 0.05;
  // Failed sweeps (one per viewpoint) before a search excludes its place (not_seen_radius_m) [count].
  int exclusion_min_failed_sweeps = 2;
  // A stall's learned obstacle is centred this far beyond the planner's clearance ahead of the robot [m].
  double learned_obstacle_ahead_m = 0.1;
  // Side of that square learned obstacle [m].
  double learned_obstacle_size_m = 0.3;
  // The planner keeps the body's half diagonal plus this off walls and furniture (the host sets the clearance) [m].
  double clearance_margin_m = 0.03;

  static constexpr const char* kDefinedIn = "core/robot/mission_config.hpp";
  // Not listed, as the host derives them from the scenario: explore (route, discovery and SLAM sections),
  // floor_plan (the walls and furniture), planner clearances (the robot's body), camera_mount, method.
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.targets, {"targets", "", {}, "names of the objects to find; empty: every smart object discovered"});
    v.field(c.localisation, {"localisation", "", {}, "the pose the mission steers by and labels from: dead_reckoning or slam"});
    v.field(c.fuse_camera, {"fuse_camera", "", {}, "with localisation slam: refined camera fixes go into the SLAM map"});
    v.field(c.label_from_map, {"label_from_map", "", {}, "with fuse_camera: a label is its mote's map estimate at the end, not the camera's fix at the robot's pose"});
    v.field(c.explore_timeout, {"explore_timeout_s", "s", Range::between(1, 1e6), "exploration ends after this, or (a route that does not loop) after twice the route at cruise speed if longer"});
    v.field(c.lost_wander_speed_mps, {"lost_wander_speed_mps", "m/s", Range::between(0, 5), "while the robot is lost it wanders straight at this speed (0: it goes on with its leg)"});
    v.field(c.lost_wander_turn_rad, {"lost_wander_turn", "rad", Range::between(0.1, 3.1416), "and turns this much on the spot after each stall"});
    v.field(c.phase_timeout, {"phase_timeout_s", "s", Range::between(1, 1e5), "travel, transfer, scan and approach each give up after this (a leg: or twice its path at cruise speed)"});
    v.field(c.sleep, {"sleep_s", "s", Range::between(0, 3600), "SLEEP sent to the other motes in Discovery Mode (covers the transfer)"});
    v.field(c.search_radius_m, {"search_radius_m", "m", Range::between(0.5, 10), "scan from this far from the mote's radio estimate"});
    v.field(c.standoff_m, {"standoff_m", "m", Range::between(0.5, 5), "look at the recognised object from this far"});
    v.field(c.standoff_near_m, {"standoff_near_m", "m", Range::between(0, 5), "when the stand-off frames miss the object, look once more from this far (0: no second look)"});
    v.field(c.label_unconfirmed, {"label_unconfirmed", "", {}, "label at once from a sweep sighting no still frame confirmed (false: try the other viewpoints first, for a still view or an agreeing sighting)"});
    v.field(c.sighting_agreement_m, {"sighting_agreement_m", "m", Range::between(0, 10), "two sweep sightings from different viewpoints this near each other confirm the object"});
    v.field(c.scan_turn_rate_rad_s, {"scan_turn_rate", "rad/s", Range::between(0.017, 3.1416), "turn rate while scanning"});
    v.field(c.scan_max_blur_px, {"scan_max_blur_px", "px", Range::between(0, 1000), "the sweep turns no faster than smears a frame by this much, by the last frame's exposure and focal length; 0: no limit"});
    v.field(c.scan_half_width_rad, {"scan_half_width", "rad", Range::between(0.17, 3.1416), "the sweep's half width around the radio estimate's direction"});
    v.field(c.scan_frame_spacing_rad, {"scan_frame_spacing", "rad", Range::between(0, 0.5236), "a scan frame within this of a heading already described is not described; 0: every frame"});
    v.field(c.viewpoints, {"viewpoints", "", Range::between(1, 16), "scan positions tried per target before giving up"});
    v.field(c.retry_moved_m, {"retry_moved_m", "m", Range::between(0, 100), "search a failed target once more if its estimate moved this far; 0: never"});
    v.field(c.not_seen_radius_m, {"not_seen_radius_m", "m", Range::between(0, 100), "after a failed search, SLAM is told the mote is not this near where it looked; 0: off"});
    v.field(c.max_bumps_per_leg, {"max_bumps_per_leg", "", Range::between(1, 100), "stalls on the way to one viewpoint before trying the next"});
    v.field(c.max_learned_detour_m, {"max_learned_detour_m", "m", Range::between(0, 1000), "a stall's obstacle that would lengthen the path more than this is not learned; 0: always learned"});
    v.field(c.sighting_depth_slack, {"sighting_depth_slack", "", Range::between(0, 0.9), "a sighting still behind a wall or outside the plan's bounds when brought this fraction of its range nearer is refused"});
    v.field(c.refine_frames, {"refine_frames", "", Range::between(1, 50), "still frames averaged for the refined position"});
    v.field(c.refine_attempts, {"refine_attempts", "", Range::between(1, 500), "frames tried at the stand-off before settling for what was seen"});
    v.field(c.settle_time, {"settle_time_s", "s", Range::between(0, 60), "after stopping, before trusting still frames"});
    v.field(c.min_blocks, {"min_blocks", "", Range::between(1, 100000), "a target with fewer descriptor blocks received is not searched for"});
    v.field(c.frame_max_features, {"frame_max_features", "", Range::between(10, 100000), "features kept per camera frame"});
    v.field(c.camera_range_sigma_fraction, {"camera_range_sigma_fraction", "", Range::between(0.001, 10), "a camera fix's range sigma, as a fraction of the range"});
    v.field(c.camera_bearing_sigma_rad, {"camera_bearing_sigma", "rad", Range::between(0.0001, 1), "a camera fix's bearing sigma"});
    v.field(c.floor_compass, {"floor_compass", "", {}, "read the heading from the floor's grid of lines and fuse it into SLAM"});
    v.field(c.floor_grid_angle_rad, {"floor_grid_angle", "rad", Range::between(-3.1416, 3.1416), "direction of the floor grid's lines in the map frame"});
    v.field(c.compass_period, {"compass_period_s", "s", Range::between(0.05, 3600), "a compass frame this often outside scanning and refining"});
    v.field(c.compass_max_yaw_rate, {"compass_max_yaw_rate", "rad/s", Range::between(0.01, 10), "frames taken while turning faster are not read"});
    v.field(c.estimate_bounds_margin_m, {"estimate_bounds_margin_m", "m", Range::between(0, 100), "a mote estimate outside the environment's box is pulled back this far inside it"});
    v.field(c.coverage_lane_spacing_m, {"coverage_lane_spacing_m", "m", Range::between(0.2, 100), "lane spacing of the coverage route made when the scenario gives no route"});
    v.field(c.coverage_margin_m, {"coverage_margin_m", "m", Range::between(0, 100), "that coverage route's inset from the floor plan's bounds"});
    v.field(c.scan_heading_tolerance_rad, {"scan_heading_tolerance", "rad", Range::between(0.001, 1), "a sweep's heading counts as reached within this"});
    v.field(c.scan_turn_gain, {"scan_turn_gain", "1/s", Range::between(0.01, 100), "sweep turn rate per radian still to turn, up to scan_turn_rate"});
    v.field(c.facing_tolerance_rad, {"facing_tolerance", "rad", Range::between(0.001, 1), "at the stand-off, the camera faces the object within this"});
    v.field(c.facing_turn_gain, {"facing_turn_gain", "1/s", Range::between(0.01, 100), "turn rate per radian of bearing error while turning to face the object"});
    v.field(c.facing_max_turn_rate_rad_s, {"facing_max_turn_rate", "rad/s", Range::between(0.01, 10), "turn-rate limit while turning to face the object"});
    v.field(c.standoff_near_step_m, {"standoff_near_step_m", "m", Range::between(0, 5), "the second look from standoff_near_m is taken only if it brings the robot at least this much nearer"});
    v.field(c.standoff_free_search_m, {"standoff_free_search_m", "m", Range::between(0, 10), "a stand-off goal inside an obstacle moves to the nearest free point within this"});
    v.field(c.camera_range_sigma_min_m, {"camera_range_sigma_min_m", "m", Range::between(0.001, 10), "floor of a camera fix's range sigma, however near the object"});
    v.field(c.exclusion_min_failed_sweeps, {"exclusion_min_failed_sweeps", "", Range::between(1, 100), "failed sweeps (one per viewpoint) before a search excludes its place"});
    v.field(c.learned_obstacle_ahead_m, {"learned_obstacle_ahead_m", "m", Range::between(0, 10), "a stall's learned obstacle is centred this far beyond the planner's clearance ahead"});
    v.field(c.learned_obstacle_size_m, {"learned_obstacle_size_m", "m", Range::between(0.01, 10), "side of that square learned obstacle"});
    v.field(c.clearance_margin_m, {"clearance_margin_m", "m", Range::between(0, 1), "the planner keeps the body's half diagonal plus this off walls and furniture"});
  }
};

}  // namespace smartobj::core::robot
