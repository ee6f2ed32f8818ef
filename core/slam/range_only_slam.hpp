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
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.hpp"
#include "core/common/rng.hpp"
#include "core/common/time.hpp"
#include "core/ports/odometry.hpp"
#include "core/ranging/calibration_table.hpp"
#include "core/ranging/path_loss.hpp"
#include "core/slam/ekf_slam.hpp"
#include "core/slam/environment_bounds.hpp"
#include "core/slam/measurement_model.hpp"
#include "core/slam/range_observation.hpp"
#include "core/slam/ring_particle_filter.hpp"
#include "core/slam/rssi_median_filter.hpp"
#include "core/slam/trilateration.hpp"

namespace smartobj::core::slam {

enum class InitMethod { kParticleFilter, kTrilateration };
const char* to_string(InitMethod m);

struct RangeOnlySlamConfig {
  ranging::PathLossModel path_loss;      // eq. (1), the paper's constants
  double sigma_db = 4.0;                 // shadowing sigma: dB-domain noise and the analytic table
  // Range sigma vs distance; empty = analytic table from sigma_db (CalibrationTable::analytic).
  std::optional<ranging::CalibrationTable> calibration;
  MeasurementDomain domain = MeasurementDomain::kDb;
  InitMethod init = InitMethod::kParticleFilter;
  common::Pose2D initial_pose;
  // The map frame is the robot's start, so the start is known exactly; a tiny prior keeps P PD.
  Eigen::Matrix3d initial_pose_cov = Eigen::Matrix3d::Identity() * 1e-9;
  MotionNoise motion;
  double gate_nis = 9.0;                 // chi^2(1) at 99.7 % (3 sigma); <= 0 disables gating
  int median_window = 1;                 // 1 = no pre-filter
  bool second_order = true;              // second-order EKF terms (measurement_model.hpp)
  EnvironmentBounds bounds;              // where motes can be (PF prior and recovery particles)
  RingParticleFilterConfig particle_filter;
  TrilaterationConfig trilateration;
};

struct MoteEstimate {
  std::uint16_t id = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();   // EKF mean, or the initialiser's current guess
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity();
  bool initialized = false;                         // true once in the EKF
  std::optional<common::Time> init_time;
  int observations = 0;                             // packets received from it
  int rejected = 0;                                 // EKF updates refused by the gate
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

  common::Pose2D pose() const { return ekf_.pose(); }
  Eigen::Matrix3d pose_cov() const { return ekf_.pose_cov(); }
  // Every mote heard so far, by increasing id.
  std::vector<MoteEstimate> motes() const;
  std::optional<MoteEstimate> mote(std::uint16_t id) const;
  // Live particle clouds (motes still initialising with the particle filter), by increasing id.
  std::vector<ParticleCloud> particle_clouds() const;
  const EkfSlam& ekf() const { return ekf_; }
  const RangeOnlySlamConfig& config() const { return config_; }

 private:
  struct Pending {
    std::unique_ptr<RingParticleFilter> pf;
    std::unique_ptr<TrilaterationInitializer> tri;
  };
  struct Book {
    int observations = 0;
    int rejected = 0;
    std::optional<common::Time> init_time;
  };
  void feed_initializer(std::uint16_t id, double rssi_dbm, common::Time time);
  void ekf_update(std::uint16_t id, double rssi_dbm);
  double range_sigma(double distance_m) const;

  RangeOnlySlamConfig config_;
  ranging::CalibrationTable table_;
  common::Rng rng_;
  EkfSlam ekf_;
  RssiMedianFilter median_;
  std::map<std::uint16_t, Pending> pending_;
  std::map<std::uint16_t, Book> book_;
};

}  // namespace smartobj::core::slam
