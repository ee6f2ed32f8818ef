#pragma once
// Range-only SLAM facade (PAPER.md 3.1-3.2): odometry in, packets in, robot pose and mote map out.
//
//   RangeOnlySlam slam(RangeOnlySlamConfig{}, common::Rng::stream(seed, "slam"));
//   slam.predict(odometry_increment);      // every odometry increment
//   slam.observe(range_observation);       // every received packet, in time order
//   slam.pose(); slam.motes(); slam.particle_clouds();
//
// A mote is unknown until its first packet; it then lives in its initialiser (particle filter, or the
// trilateration baseline) and joins the EKF when that has converged. A mote never heard never exists.
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/config_fields.hpp"
#include "core/common/pose2d.hpp"
#include "core/common/rng.hpp"
#include "core/common/time.hpp"
#include "core/ports/odometry.hpp"
#include "core/ranging/calibration_table.hpp"
#include "core/ranging/path_loss.hpp"
#include "core/ranging/range_sensor_model.hpp"
#include "core/ranging/wall_loss_model.hpp"
#include "core/slam/camera_fix.hpp"
#include "core/slam/ekf_slam.hpp"
#include "core/slam/heading_fix.hpp"
#include "core/slam/environment_bounds.hpp"
#include "core/slam/information_window.hpp"
#include "core/slam/innovation_monitor.hpp"
#include "core/slam/measurement_model.hpp"
#include "core/slam/mote_exclusion.hpp"
#include "core/slam/range_observation.hpp"
#include "core/slam/ring_particle_filter.hpp"
#include "core/slam/pose_consistency_monitor.hpp"
#include "core/slam/relocalisation_config.hpp"
#include "core/slam/robot_relocaliser.hpp"
#include "core/slam/rssi_median_filter.hpp"
#include "core/slam/sensor_calibration.hpp"
#include "core/slam/trilateration.hpp"

namespace smartobj::core::slam {

enum class InitMethod { kParticleFilter, kTrilateration };
const char* to_string(InitMethod m);
}  // namespace smartobj::core::slam

template <>
struct smartobj::core::config::EnumNames<smartobj::core::slam::InitMethod> {
  static constexpr std::array values{std::pair{slam::InitMethod::kParticleFilter, "particle_filter"},
                                     std::pair{slam::InitMethod::kTrilateration, "trilateration"}};
};
template <>
struct smartobj::core::config::EnumNames<smartobj::core::slam::MeasurementDomain> {
  static constexpr std::array values{std::pair{slam::MeasurementDomain::kDb, "db"},
                                     std::pair{slam::MeasurementDomain::kRange, "range"}};
};

namespace smartobj::core::slam {

struct RangeOnlySlamConfig {
  // What a packet measures (range_sensor_model.hpp). rssi: everything below as the paper has it. The range
  // kinds read RangeObservation::range_m and use it as it is: the EKF and the particle filter work on ranges
  // with the sensor's sigma (domain, sigma_db, the walls and the shadowing settings are RSSI's and do not
  // apply), and the innovation monitor does not watch them (RangeOnlySlam::join says why).
  ranging::RangeSensorModel sensor;
  // The sensor's calibration states (sensor_calibration.hpp): estimated with these prior sigmas where > 0.
  SensorCalibrationPrior self_calibration;
  ranging::PathLossModel path_loss;      // eq. (1), the paper's constants
  double sigma_db = 4.0;                 // shadowing sigma: dB-domain noise and the analytic table
  // Range sigma vs distance; empty = analytic table from sigma_db (CalibrationTable::analytic).
  std::optional<ranging::CalibrationTable> calibration;
  MeasurementDomain domain = MeasurementDomain::kDb;
  // Walls between robot and mote and their losses (empty: free space, the paper's model). Used by the
  // particle filter and the EKF; the trilateration baseline cannot use them (it has no mote position to
  // know which walls a range went through until it has solved).
  ranging::WallLossModel walls;
  InitMethod init = InitMethod::kParticleFilter;
  common::Pose2D initial_pose;
  // The map frame is the robot's start, so the start is known exactly; a tiny prior keeps P PD.
  Eigen::Matrix3d initial_pose_cov = Eigen::Matrix3d::Identity() * 1e-9;
  MotionNoise motion;
  // Odometry bias states (odometry_bias.hpp) and their prior sigmas; all 0 (the paper): not estimated.
  OdometryBiasPrior odometry_bias;
  double gate_nis = 9.0;                 // chi^2(1) at 99.7 % (3 sigma); <= 0 disables gating
  // Shadowing decorrelation distance (Gudmundson): consecutive packets of a mote share most of their
  // shadowing unless the robot moved well over this between them. 0 treats every packet as independent
  // (the paper). > 0 weighs each packet by the distance the robot travelled since that mote's previous
  // packet: with rho = exp(-moved / d), its noise variance is multiplied by (1 + rho) / (1 - rho), the
  // variance factor of the mean of an AR(1) sequence, and a packet heard while the robot stood still
  // (rho > kMaxShadowingCorrelation) is not used at all. Why: 1 Hz HELLOs at 0.4 m/s are 0.4 m apart,
  // rho = 0.82 at 2 m, so the independent-packet filter believed ~10x more information than it had; its
  // particle filters converged on their first few metres of correlated error (measured in the office:
  // joins within 20 s, mote errors of 1.5-3 m, robot NEES 25).
  double shadowing_decorrelation_m = 0.0;  // a simulated building's default is 2 m, tracked (sim/scenario/scenario.hpp)
  // Track each mote's shadowing as a state (correlated_shadowing.hpp), dB domain with particle-filter
  // initialisation: the particles carry it and the EKF holds it ([x_m, y_m, s_m] per mote), so each
  // packet is used with the exact AR(1) likelihood (shadowing sigma_db, correlation from
  // shadowing_decorrelation_m) instead of an inflated variance. independent_noise_db: the per-packet noise
  // on top (fast fading, the register's rounding). The innovation monitor still sees the inflated view.
  bool track_shadowing = false;
  double independent_noise_db = 2.0;
  int median_window = 1;                 // 1 = no pre-filter
  bool second_order = true;              // second-order EKF terms (measurement_model.hpp)
  EnvironmentBounds bounds;              // where motes can be (PF prior and recovery particles)
  RingParticleFilterConfig particle_filter;
  TrilaterationConfig trilateration;
  // A mote in the EKF whose recent innovations are biased beyond chance (innovation_monitor.hpp) leaves
  // the state and is initialised again: from all its packets when it joined from the particle filter
  // (rival_margin below), else its initialiser fed with the packets of the biased window (the ones that
  // show where it is not). Why: a particle filter that converged on the wrong mode, or a
  // trilateration fix from a poor geometry, otherwise stays wrong for the rest of the run, the EKF
  // dragging the robot to fit it. Particle-filter initialisation in the dB domain only
  // (range_only_slam.cpp says why). Such a mote is re-initialised too when its estimate leaves the
  // environment's box by more than left_environment_margin_m; `enabled = false` turns both off.
  InnovationMonitorConfig reinitialisation;
  // A mote that joined from its particle filter keeps that filter's likelihood grid, fed with every later
  // packet of it (RingParticleFilter::add_evidence): the likelihood of all its packets over the environment.
  // It is re-initialised too when a place farther than the filter's ambiguity_radius_m from its EKF
  // estimate explains them all better than any place near it by more than this log-likelihood margin
  // (<= 0: no such test); and when it is re-initialised, for whatever reason, the new cloud is drawn from
  // that grid (RingParticleFilter::restart), so from all its packets, not from the monitor's window.
  // Why: the monitor sees only a window of recent innovations, and in the mission a packet is worth a tenth
  // of an independent one or less, so it needs 100-200 s near the mote to judge; a mote that joined on the
  // wrong mode while the robot drove elsewhere stayed there. Off with `reinitialisation.enabled`, like the
  // monitor. A camera fix of the mote drops the grid: radio evidence then no longer overrules it.
  double rival_margin = 6.0;
  // A mote still initialising (particle filter) is reported, and so targeted by the mission, at its likelihood
  // grid's posterior mode (RingParticleFilter::posterior_mode, which says why) instead of its cloud's dominant
  // cluster: with two modes, which one a cloud sits on depends on its random stream; the grid does not
  // (bench/slam/README.md: 100 office missions at 6 dB, mean error 0.6181 -> 0.6086 m).
  bool pending_from_grid = true;
  // A mote in the EKF whose estimate leaves the environment's box by more than this is initialised again
  // (with reinitialisation.enabled); one on the boundary, estimated a little beyond it by noise, stays.
  // Office mission at 6 dB, 100 seeds: 0.25 and 0.5 m re-initialise 2 and 1 of 800 motes; 1 m lets a mote
  // that converged on the wrong side walk out of the building.
  double left_environment_margin_m = 0.5;
  // The robot's own pose watched against the map (pose_consistency_monitor.hpp) and found again from it when
  // wrong (robot_relocaliser.hpp). While lost, the EKF only predicts: packets of mapped motes weigh the pose
  // search, those of motes still initialising are held and given to their initialisers, moved by the
  // correction, once the pose is found; heading fixes and camera fixes of placed motes' objects weigh the search
  // instead of the EKF (a fix against a wrong pose would place its mote wrong).
  // Watched where the innovation monitor is (join() lists where), as it reads the same innovations.
  RelocalisationConfig relocalisation;

  static constexpr const char* kDefinedIn = "core/slam/range_only_slam.hpp";
  // Not listed, as the host derives them from its world or the log: calibration (a table, from a file),
  // walls, initial_pose(_cov), bounds, path_loss.rssi_offset_dbm.
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.init, {"init", "", {}, "how a new mote is initialised: particle_filter (the paper) or trilateration (the baseline it replaces)"});
    v.field(c.domain, {"domain", "", {}, "EKF update on the RSSI in dB, or on the range from eq. (1)"});
    v.field(c.sigma_db, {"sigma_db", "dB", Range::between(0.1, 30), "the shadowing sigma the filter assumes (and its analytic range-sigma table)"});
    v.field(c.median_window, {"median_window", "", Range::between(1, 31), "RSSI median pre-filter length per mote (1 = none)"});
    v.field(c.gate_nis, {"gate_nis", "", Range::between(0, 1e6), "Mahalanobis gate on a packet's innovation (0: none)"});
    v.field(c.second_order, {"second_order", "", {}, "second-order EKF terms of the range model"});
    v.field(c.shadowing_decorrelation_m, {"shadowing_decorrelation_m", "m", Range::between(0, 1000), "decorrelation distance of the shadowing the filter assumes (0: packets independent, the paper)"});
    v.field(c.track_shadowing, {"track_shadowing", "", {}, "track each mote's shadowing as a state (exact AR(1) likelihood) instead of inflating variances"});
    v.field(c.independent_noise_db, {"independent_noise_db", "dB", Range::between(0.1, 30), "with track_shadowing: per-packet noise on top of the shadowing"});
    v.field(c.rival_margin, {"rival_margin", "", Range::between(0, 1000), "a joined mote is initialised again when a place away from it explains its packets better by this log-likelihood (0: off)"});
    v.field(c.pending_from_grid, {"pending_from_grid", "", {}, "a mote still initialising is reported at its likelihood grid's posterior mode, not its cloud's cluster"});
    v.field(c.left_environment_margin_m, {"left_environment_margin_m", "m", Range::between(0, 1000), "a joined mote estimated farther than this outside the environment's box is initialised again"});
    v.section("sensor", c.sensor);
    v.section("self_calibration", c.self_calibration);
    v.section("path_loss", c.path_loss);
    v.section("motion_noise", c.motion);
    v.section("odometry_bias", c.odometry_bias);
    v.section("particle_filter", c.particle_filter);
    v.section("trilateration", c.trilateration);
    v.section("reinitialisation", c.reinitialisation);
    v.section("relocalisation", c.relocalisation);
  }
};

inline constexpr double kMaxShadowingCorrelation = 0.98;

// What is wrong with the sensor's setup as a whole, for a boundary to report (a key alone is checked by its
// range): a table sensor with no calibration table. nullopt when it is sound.
std::optional<std::string> sensor_setup_problem(const RangeOnlySlamConfig& c);

struct MoteEstimate {
  std::uint16_t id = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();   // EKF mean, or the initialiser's current guess
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity();
  bool initialised = false;                         // true once in the EKF
  std::optional<common::Time> init_time;
  int observations = 0;                             // packets received from it
  int rejected = 0;                                 // EKF updates refused by the gate
  int reinitialisations = 0;                        // times it left the EKF as inconsistent or excluded
};

struct ParticleCloud {
  std::uint16_t id = 0;
  std::vector<Particle> particles;
};

class RangeOnlySlam {
 public:
  RangeOnlySlam(RangeOnlySlamConfig config, common::Rng rng);

  void predict(const ports::OdometryIncrement& u);
  void observe(const RangeObservation& obs);
  // A mote whose position is known beforehand (a previous map, a surveyed anchor): joins the EKF at once
  // as robot + offset with covariance `offset_cov` (EkfSlam::add_mote). False if already known.
  bool add_known_mote(std::uint16_t id, const Eigen::Vector2d& mean, const Eigen::Matrix2d& offset_cov,
                      common::Time time);

  // A camera fix of a mote's object from the robot's current pose (PAPER.md's future work: camera
  // observations fused into the SLAM filter; camera_fix.hpp). A mote in the EKF gets two scalar updates
  // (range, then bearing, whose Jacobian includes the heading), ungated: the recogniser has already made the
  // association, and a radio estimate metres off is exactly what the camera is there to correct. A mote
  // still initialising joins the EKF from the fix at once (its particle filter is dropped). False when the
  // mote was never heard or the fix is degenerate (range below 5 cm, non-finite, sigmas not positive).
  bool observe_fix(const CameraFix& fix);
  // A heading fix (heading_fix.hpp): one scalar update of the heading, gated like a range (gate_nis), and
  // through the pose's cross-covariances it moves the robot's position and the motes too. False when gated
  // out or degenerate (non-finite, sigma not positive).
  bool observe_heading(const HeadingFix& fix);
  // The mote is not in the exclusion's disc (mote_exclusion.hpp). Its particle filter, the live one and every
  // later one, gives that disc no weight and draws no recovery particle there. A mote in the EKF whose
  // estimate lies in the disc leaves the EKF and is initialised again, as a biased one is (reinitialise).
  // Why: a particle filter that converged on the wrong mode stays there while the packets along the route
  // favour it, and a failed camera search is evidence the radio cannot give (bench/mission/README.md).
  // The trilateration baseline does not place a mote in a disc either. False, and nothing
  // changes, when the mote was never heard, the disc is degenerate (non-finite, radius <= 0), or the discs
  // would leave less than kMinFreeShare of the environment to the mote: a filter with nowhere to go would
  // weigh every particle zero and never converge.
  bool exclude(const MoteExclusion& exclusion);
  static constexpr double kMinFreeShare = 0.1;

  common::Pose2D pose() const { return ekf_.pose(); }
  Eigen::Matrix3d pose_cov() const { return ekf_.pose_cov(); }
  OdometryBiasEstimate odometry_bias() const { return ekf_.odometry_bias(); }
  // The sensor's calibration as estimated so far (all 0 where not estimated), and the raw states with sigmas.
  ranging::SensorCalibration calibration() const;
  SensorCalibrationEstimate calibration_estimate() const { return ekf_.calibration(); }
  // Every mote heard so far, by increasing id.
  std::vector<MoteEstimate> motes() const;
  std::optional<MoteEstimate> mote(std::uint16_t id) const;
  // Live particle clouds (motes still initialising with the particle filter), by increasing id.
  std::vector<ParticleCloud> particle_clouds() const;
  // The robot is lost from the moment many mapped motes disagree with its pose at once until the pose search
  // finds it again (RangeOnlySlamConfig::relocalisation); each declaration and each finding is counted.
  bool robot_lost() const { return relocaliser_.has_value(); }
  int times_lost() const { return times_lost_; }
  int relocalisations() const { return relocalisations_; }
  // Times the heading was widened to take refused compass fixes (RelocalisationConfig::heading_reset_fixes).
  int heading_resets() const { return heading_resets_; }
  const EkfSlam& ekf() const { return ekf_; }
  const RangeOnlySlamConfig& config() const { return config_; }

 private:
  struct Pending {
    std::unique_ptr<RingParticleFilter> pf;
    std::unique_ptr<TrilaterationInitialiser> tri;
  };
  struct Book {
    int observations = 0;
    int rejected = 0;
    std::optional<common::Time> init_time;
    std::optional<double> travelled_at_last_use_m;  // robot odometry path length at the last packet used
    int reinitialisations = 0;
    std::vector<ExcludedDisc> excluded;             // where it is known not to be (exclude)
    std::optional<InnovationMonitor> monitor;       // while in the EKF
    InformationWindow<RingMeasurement> recent;      // the packets of the monitor's window, to re-seed from
    // While in the EKF, after joining from the particle filter: that filter, holding all the packets in its
    // likelihood grid (RangeOnlySlamConfig::rival_margin).
    std::unique_ptr<RingParticleFilter> evidence;
    // With calibration states: the robot position of every packet used, for calibration_jacobian.
    std::vector<Eigen::Vector2d> heard;
  };
  // A packet's shadowing correlation with its mote's previous used packet, and the variance factor that
  // inflates it where the shadowing is not tracked (and in the innovation monitor's view); nullopt: the
  // robot has not moved enough for it to carry new information, do not use it.
  struct Decorrelation {
    double rho = 0.0;
    double inflation = 1.0;
  };
  std::optional<Decorrelation> decorrelation(Book& book);
  void feed_initialiser(std::uint16_t id, const RingMeasurement& m, common::Time time);
  // The environment minus where the mote is known not to be.
  EnvironmentBounds bounds_of(std::uint16_t id) const;
  // `from_packets`: the estimate was made from the mote's packets (Book::heard), so it depends on the
  // calibration they were read with (EkfSlam::add_mote); false for a mote placed otherwise.
  void join(std::uint16_t id, const Eigen::Vector2d& mean, const Eigen::Matrix2d& offset_cov, common::Time time,
            const ShadowingJoin& shadowing = {}, bool from_packets = false);
  // d mean / d calibration of a least-squares fit of `mean` to the packets in `heard`.
  Eigen::Matrix2d calibration_jacobian(const Eigen::Vector2d& mean, const std::vector<Eigen::Vector2d>& heard) const;
  void ekf_update(std::uint16_t id, double rssi_dbm, const Decorrelation& d, common::Time time);
  void reinitialise(std::uint16_t id, common::Time time);
  // The pose monitor fed with one packet's innovation of a mapped mote; true when that declared the robot lost.
  bool robot_declared_lost(std::uint16_t id, double innovation, double r, double hph, double nominal_variance,
                           common::Time time);
  // A packet heard while lost (robot_relocaliser.hpp): it weighs the pose search or is held.
  void observe_while_lost(std::uint16_t id, double z, const Decorrelation& d, common::Time time);
  // Where a mote stands for the pose watch and search: its EKF estimate, or its grid's posterior cluster while
  // initialising if that is sharp (RelocalisationConfig::placed_sigma_m); nullopt: not placed yet.
  struct PlacedMote {
    Eigen::Vector2d mean;
    Eigen::Matrix2d cov;
  };
  std::optional<PlacedMote> placed(std::uint16_t id) const;
  // A packet of a mote still initialising, before its initialiser takes it: the pose watch sees its innovation
  // against the grid's cluster if placed. True when that declared the robot lost.
  bool watch_pending(std::uint16_t id, double z, const Decorrelation& d, common::Time time);
  // The expected reading of `mote` from `at` and its slope in the distance.
  std::pair<double, double> expected_reading(const Eigen::Vector2d& at, const Eigen::Vector2d& mote) const;
  // The log-likelihood of packet `z` of a mapped mote (mean, cov) were the robot at `at`.
  double packet_log_likelihood(double z, const Decorrelation& d, const Eigen::Vector2d& at, const Eigen::Vector2d& mote,
                               const Eigen::Matrix2d& mote_cov) const;
  // When the pose search has found the robot: the EKF's pose reset to it, the held packets given on.
  void relocalise_if_found(common::Time time);
  // The log-likelihood of a camera fix of a placed mote's object were the robot at `at`.
  double fix_log_likelihood(const CameraFix& fix, const PlacedMote& mote, const common::Pose2D& at) const;
  // `z`: the packet's dBm (rssi) or range in metres (range kinds).
  RingMeasurement ring_measurement(double z, const Decorrelation& d) const;
  double range_sigma(double distance_m) const;
  // Range kinds: a reading with the current calibration divided out, z = (1 + s) d + b -> d.
  double calibrated_range(double z) const;
  // The second-order terms of mote id's reading (measurement_model.hpp), in the reading's units; with
  // calibration states, over the mote's offset and the calibration jointly.
  SecondOrderTerms second_order(std::uint16_t id, const ranging::PathLossModel& path_loss) const;
  void fill_range_update(ScalarMeasurement& m, double z, const MeasurementPrediction& pred, const SecondOrderTerms& so,
                         double& independent_variance) const;
  bool ranges() const { return config_.sensor.measures_range(); }
  MeasurementDomain domain() const { return ranges() ? MeasurementDomain::kRange : config_.domain; }

  RangeOnlySlamConfig config_;
  ranging::CalibrationTable table_;
  common::Rng rng_;
  EkfSlam ekf_;
  RssiMedianFilter median_;
  std::map<std::uint16_t, Pending> pending_;
  std::map<std::uint16_t, Book> book_;
  double travelled_m_ = 0.0;  // odometry path length so far
  PoseConsistencyMonitor pose_monitor_;
  std::optional<RobotRelocaliser> relocaliser_;  // while the robot is lost
  std::optional<common::Rng> relocalisation_rng_;  // seeded from rng_ when lost: a run never lost draws nothing more
  struct HeldPacket {
    std::uint16_t id;
    RingMeasurement m;
    common::Time time;
  };
  std::vector<HeldPacket> held_;  // packets of motes still initialising, heard while lost
  int times_lost_ = 0;
  int relocalisations_ = 0;
  int heading_resets_ = 0;
  std::deque<double> refused_headings_;  // innovations of the heading fixes the gate refused in a row
  common::Time rearm_at_ = common::Time::zero();  // the detector judges packets from then on (rearm_s)
};

}  // namespace smartobj::core::slam
