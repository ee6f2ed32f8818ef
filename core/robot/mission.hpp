#pragma once
// The robot's whole mission (PAPER.md steps 1-4, section 5), on the ports only:
//
//   explore ──► choose target ──► travel ──► Discovery Mode ──► scan ──► approach ──► refine ──► label ─┐
//      (route or coverage,        (A* on the     (SLEEP others,     (turn in place,   (to the       (still frames
//       HELLO + range-only SLAM)   floor plan)    DESCRIPTOR_REQUEST) camera on)        stand-off)    averaged)
//        ▲                                                                                             │
//        └───────────────────────────────── next target (nearest unvisited / wanted) ◄────────────────┘
//
// Every phase has a timeout and a way out: a target whose mote sends no usable descriptors, whose object
// never shows up from any viewpoint, or that cannot be reached is given up with the reason in an event,
// and the mission goes on with the next one. The mission is done when no target is left.
// Steering and labelling use dead reckoning or the SLAM pose (MissionConfig::localisation); the targets
// come from the SLAM map, which shares dead reckoning's frame (the start). With MissionConfig::floor_compass
// the camera also gives SLAM the heading, from a frame a second in every phase (core/vision/floor_compass.hpp).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/rng.hpp"
#include "core/ports/camera.hpp"
#include "core/robot/explorer.hpp"
#include "core/robot/mission_config.hpp"
#include "core/robot/mission_event.hpp"
#include "core/robot/passage_probe.hpp"
#include "core/robot/pose_track.hpp"
#include "core/robot/robot_observer.hpp"
#include "core/robot/stall_recovery.hpp"
#include "core/robot/target_queue.hpp"
#include "core/robot/waypoint_follower.hpp"
#include "core/vision/descriptor_cloud.hpp"
#include "core/vision/recogniser.hpp"

namespace smartobj::core::robot {

enum class MissionPhase { kExplore, kTravel, kTransfer, kScan, kApproach, kRefine, kDone };
const char* to_string(MissionPhase p);

// A mote labelled with the object the camera found for it.
struct ObjectLabel {
  std::uint16_t mote_id = 0;
  std::string name;               // the mote's HELLO name
  // Camera-refined, map frame. A label in the map (in_map: fuse_camera with label_from_map) is that mote's
  // map estimate, which moves on with the map (Mission::labels()); otherwise the camera's fix placed at the
  // robot's pose.
  common::Point2D position;
  bool in_map = false;
  common::Point2D coarse;         // the radio-only estimate when the camera search began
  common::Time time;
  int detections = 0;             // frames behind `position`
  bool refined = false;           // false: only the scan sighting (the stand-off frames failed)
  // What the camera alone measured: the object in the robot's frame (x forward, y left) at `seen_at`,
  // averaged over the detections. With the true pose at that time it scores the camera apart from drift.
  common::Point2D relative;
  common::Time seen_at;
};

// Why a target was given up, for the host to tell apart the radio's, the planner's and the camera's failures.
enum class GiveUpKind {
  kUnreachable,  // no viewpoint of its estimate could be reached
  kNotSeen,      // swept from its viewpoints without recognising the object
  kTransfer,     // its descriptors could not be had (transfer timed out, none held, request refused)
  kCamera,       // no camera frame arrived during a sweep: the camera, not the search, failed
};

struct GiveUp {
  GiveUpKind kind = GiveUpKind::kTransfer;
  std::string reason;          // as in the gave_up event
  common::Point2D coarse;      // the radio estimate the search was planned around
};

class Mission {
 public:
  // All ports must outlive the mission.
  Mission(MissionConfig config, ports::Drive& drive, ports::Odometry& odometry, ports::Radio& radio,
          ports::Timer& timer, ports::Camera& camera, common::Rng slam_rng);
  ~Mission();
  Mission(const Mission&) = delete;
  Mission& operator=(const Mission&) = delete;

  void start();
  bool done() const { return phase_ == MissionPhase::kDone; }
  // Camera frames given to the recogniser so far (scans and stand-offs): the camera's share of the run's cost.
  int frames_described() const { return frames_described_; }
  MissionPhase phase() const { return phase_; }
  // The pose the mission steers by and labels from (config().localisation).
  common::Pose2D pose() const {
    return config_.localisation == Localisation::kSlam ? explorer_.slam().pose()
                                                       : explorer_.driver().odometry_estimate().pose();
  }

  const Explorer& explorer() const { return explorer_; }
  Explorer& explorer() { return explorer_; }
  // The labels; one from the map (label_from_map) is at its mote's current estimate, or where it was if the
  // mote has left the map since.
  std::vector<ObjectLabel> labels() const;
  // By mote: the last time each target was given up (a later label does not remove it).
  const std::map<std::uint16_t, GiveUp>& given_up() const { return given_up_; }
  const MissionConfig& config() const { return config_; }
  // The route explored (the scenario's, or the coverage pattern made for it).
  const std::vector<common::Point2D>& exploration_route() const { return config_.explore.route.waypoints; }

  // Gets every report of the mission and of its Explorer and Discovery (RobotObserver): the mission's events
  // and recognitions, SLAM's inputs, discoveries. A host observes here, not through explorer(), whose
  // reports the mission takes first (odometry for its pose track, finished transfers). Null: reports nobody.
  void set_observer(RobotObserver* observer) { relay_.set_next(observer); }

 private:
  struct Target;
  // The explorer's observer, through which the mission's own reports go out too: odometry extends the
  // pose track and a finished transfer moves the mission on, then everything goes on to the host's observer.
  struct ExplorerRelay final : ObserverRelay {
    explicit ExplorerRelay(Mission& m) : mission(m) {}
    void on_odometry(const ports::OdometryIncrement& inc) override;
    void on_transfer(const TransferStatus& s) override;
    Mission& mission;
  };

  void tick();
  void emit(MissionEventType type, std::uint16_t mote, const std::string& detail = {});
  void finish_exploration(const std::string& why);
  void choose_target();
  bool go_to_next_viewpoint();
  bool drive_to(common::Point2D goal);
  void start_leg(std::vector<common::Point2D> path);
  void enter_discovery_mode();
  void on_transfer(const TransferStatus& s);
  void start_scan();
  void on_frame(const ports::CameraFrame& frame);
  // Whether a scan frame at this heading is to be described (MissionConfig::scan_frame_spacing_rad); if so it
  // is recorded as described.
  bool new_scan_heading(double heading);
  // A scan's sighting at `seen`, from a robot at `at` at `time` (mid-exposure), in a frame of intrinsics `k`.
  void on_sighting(const vision::Recognition& r, const ports::CameraIntrinsics& k, const common::Pose2D& at,
                   common::Point2D seen, common::Time time);
  // The floor compass (MissionConfig::floor_compass): the frame's heading reading into SLAM.
  void read_compass(const ports::CameraFrame& frame);
  // Outside scanning and refining, the camera streams only for the compass's next frame.
  void schedule_compass_frame();
  // Drive to `distance` from the sighted object on the line from it to the robot, then face it and refine.
  void approach(double distance);
  void start_refine();
  // The stand-off frames are done (or the stand-off cannot be reached): a label from what they saw; else one
  // look from nearer (Target::looked_closer); else a label from the sighting if an earlier unconfirmed one of
  // this target agrees with it, or at once with MissionConfig::label_unconfirmed; else on to the next
  // viewpoint with the sighting kept.
  void end_refine();
  // The target's viewpoints are used up: labelled from its last unconfirmed sighting if it had one, else
  // given up for `reason` (a failed search).
  void search_ended(const std::string& reason);
  void label(bool refined);
  // `search_failed`: the camera search around the estimate found nothing (no viewpoint saw the object or
  // could be reached), which a later estimate may change, or, when no sweep was made at all, a later way
  // there (TargetQueue::unreached); the other give-ups are final.
  void give_up(const std::string& reason, bool search_failed = false);
  // A give-up for now, on a failure of the mote or the camera rather than of the search: a failed transfer is
  // tried once more at the end if the mote is heard again (TargetQueue::transfer_failed), a camera that gave no
  // frame once more at the end whatever (TargetQueue::unreached). Nothing is told to SLAM.
  void give_up_for_now(GiveUpKind kind, const std::string& reason);
  // A search that ended on failed sweeps: SLAM learns where the mote is not (MissionConfig::not_seen_radius_m).
  void exclude_searched_place(const Target& t);
  // Every mote the mission may visit (replied, wanted), with its radio estimate now.
  std::vector<Candidate> candidates() const;
  void set_phase(MissionPhase p);
  void drive_leg();
  void learn_obstacle();
  // The pose legs steer by: pose() shifted by the passage probe's offset (none outside a probe).
  common::Pose2D steering_pose() const;
  bool mid_recovery() const;
  void replan_if_recovered();
  void command(double v, double omega);
  // Each tick: SLAM's verdict on its own pose (RangeOnlySlam::robot_lost) told as an event, and a pose found
  // again acted on (mission_localisation.cpp).
  void watch_localisation();
  void resume_from_found_pose();
  // Whether the robot wanders this tick (lost, in a phase that drives or looks; lost_wander_speed_mps > 0).
  bool wandering() const;
  void wander();
  // A mote estimate pulled back inside the building (biased ranges can push one outside it).
  common::Point2D clamped_to_bounds(const slam::MoteEstimate& est) const;

  ExplorerRelay relay_{*this};  // first: it outlives the parts that report through it
  MissionConfig config_;
  ports::Drive& drive_;
  ports::Timer& timer_;
  ports::Camera& camera_;
  Explorer explorer_;
  std::optional<GridPlanner> planner_;
  std::unique_ptr<vision::FeatureExtractor> extractor_;
  PoseTrack track_;
  StallRecovery recovery_;
  std::optional<WaypointFollower> leg_;
  std::optional<common::Point2D> leg_goal_;
  bool replan_pending_ = false;
  int leg_bumps_ = 0;  // stalls since the current viewpoint was chosen
  PassageProbe probe_;  // stalls in an open passage (max_learned_detour_m); reset with every new leg goal
  int target_probes_ = 0;  // passage probes spent on the current target

  MissionPhase phase_ = MissionPhase::kExplore;
  int frames_described_ = 0;
  double blur_px_per_rad_s_ = 0.0;  // px of smear per rad/s of turn in the last frame: fx * exposure (0: none yet)
  common::Time phase_start_;
  common::Time explore_allowance_;  // explore_timeout, or longer for a long route
  common::Time leg_allowance_;      // this travel or approach phase's: phase_timeout, or longer for a long leg
  common::Time last_leg_allowance_;  // of the leg started last (a replan does not extend a running phase)
  std::unique_ptr<Target> target_;
  TargetQueue queue_;
  std::vector<ObjectLabel> labels_;
  std::map<std::uint16_t, GiveUp> given_up_;
  ports::TimerHandle tick_timer_;
  int times_lost_seen_ = 0;        // SLAM's counts as last told
  std::optional<double> wander_heading_;  // the odometry heading a wander's turn on the spot is turning to
  bool wander_escaping_ = false;          // a stall's escape under way while wandering
  double wander_side_ = 1.0;              // the next turn's side
  int relocalisations_seen_ = 0;
  common::Time next_compass_frame_;
};

}  // namespace smartobj::core::robot
