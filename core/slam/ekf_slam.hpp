#pragma once
// EKF for range-only SLAM (PAPER.md 3.1): state [x, y, theta, x_m1, y_m1, ...], growing as motes join.
// With shadowing states (RangeOnlySlamConfig::track_shadowing) each mote's block is [x_m, y_m, s_m], s_m the
// current shadowing of its link in dB (not the turn scale error s of the robot block), an AR(1) state along the robot's travel (correlated_shadowing.hpp).
// With an OdometryBiasPrior the robot block also holds the odometry's bias (odometry_bias.hpp):
// [x, y, theta, (b), (s), x_m1, y_m1, ...]. No measurement depends on it directly (H is zero there); the
// prediction does, and updates move it through its correlation with the pose. With calibration states
// (sensor_calibration.hpp) the robot block ends with them: [..., (c1), (c2), x_m1, ...], constant in the
// prediction, and every range or RSSI update's H has a term on them.
//
// Cost model (why the code looks the way it does):
//  - predict touches the robot rows/columns only: O(n) (F is identity on the motes);
//  - a scalar update has H with 4 non-zeros (robot x, y; mote x, y; a fifth, heading, for a camera
//    bearing), so P H^T is 4-5 columns of P (O(n))
//    and the covariance update is one symmetric rank-two correction over the live n x n block: O(n^2),
//    with no n x n temporary;
//  - joining reserves capacity by doubling, so a map of n motes costs O(n^2) amortised to build.
// The covariance update is the Joseph form (I-KH)P(I-KH)^T + K R K^T written out for a scalar
// measurement: P - K v^T - v K^T + s K K^T with v = P H^T, s = H P H^T + R. Each entry is computed by
// an expression symmetric in (i, j), so P stays bit-exactly symmetric; Joseph keeps it PSD under
// rounding and under a suboptimal gain.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.hpp"
#include "core/ports/odometry.hpp"
#include "core/slam/motion_model.hpp"
#include "core/slam/odometry_bias.hpp"
#include "core/slam/sensor_calibration.hpp"

namespace smartobj::core::slam {

// One linearised scalar measurement of a mote already in the state.
struct ScalarMeasurement {
  double innovation = 0.0;      // z - h(mu)
  double variance = 0.0;        // R > 0
  Eigen::Vector2d d_robot;      // d h / d (robot x, y)
  Eigen::Vector2d d_mote;       // d h / d (mote x, y)
  double d_theta = 0.0;         // d h / d (robot heading): 0 for a range, -1 for a bearing
  double d_shadowing = 0.0;     // d h / d (the mote's shadowing state): 1 for a tracked RSSI, else 0
  // d h / d (the sensor's two calibration states, sensor_calibration.hpp); ignored where not estimated.
  std::array<double, 2> d_calibration{0.0, 0.0};
};

// A joining mote's shadowing state: its mean, variance and covariance with the mote's offset from the robot.
struct ShadowingJoin {
  double mean = 0.0;
  double variance = 0.0;  // 0: the prior's
  Eigen::Vector2d cross = Eigen::Vector2d::Zero();
};

// The bias states' estimate; a sigma of 0 means that state is not estimated (its value stays 0).
struct OdometryBiasEstimate {
  OdometryBias mean;
  double curvature_sigma_rad_per_m = 0.0;
  double turn_scale_sigma = 0.0;
};

struct UpdateOutcome {
  bool applied = false;
  double nis = 0.0;             // normalised innovation squared, y^2 / S
  double innovation_variance = 0.0;  // S = H P H^T + R
};

class EkfSlam {
 public:
  // shadowing_sigma_db > 0 gives every mote a shadowing state with that prior sigma; calibration_sigma's
  // entries > 0 give the sensor's two calibration quantities a state each, with that prior sigma about 0.
  EkfSlam(const common::Pose2D& initial_pose, const Eigen::Matrix3d& initial_cov, MotionNoise noise,
          OdometryBiasPrior bias_prior = {}, double shadowing_sigma_db = 0.0,
          std::array<double, 2> calibration_sigma = {0.0, 0.0});

  void predict(const ports::OdometryIncrement& u);

  // Joins a mote by the inverse observation model m = p_robot + delta, delta ~ N(mean - p_robot, offset_cov),
  // independent of the state: P_mm = P_pp + offset_cov, P_m,* = P_p,*. This carries the cross-covariance
  // with the robot pose (and through it with every mote) that the initialiser's estimate has because it
  // was measured from the robot. Returns false if `id` is already in the state.
  // With calibration states, `calibration_jacobian` (d mean / d (c1, c2), columns of states not estimated
  // ignored) says how the initialiser's estimate depends on the calibration it used: the mote then joins as
  // m = p_robot + J (c - c_hat) + delta, correlated with the calibration as it was measured. Why: a mote
  // placed from ranges that over-read by 5 % is placed 5 % too far, and joined as independent of the scale
  // it would hold the too-large map against the scale. No gain from it is measured yet (bench/slam/README.md,
  // "Range sensors and self-calibration").
  bool add_mote(std::uint16_t id, const Eigen::Vector2d& mean, const Eigen::Matrix2d& offset_cov,
                const ShadowingJoin& shadowing = {},
                const Eigen::Matrix2d& calibration_jacobian = Eigen::Matrix2d::Zero());
  // Before a tracked packet: the mote's shadowing state decays by rho (its correlation with the last
  // packet) towards the prior, s <- rho s + sqrt(1 - rho^2) sigma w. O(n). No-op without shadowing states.
  void predict_shadowing(std::uint16_t id, double rho);
  bool has_shadowing_states() const { return block_ == 3; }
  double shadowing_mean(std::uint16_t id) const;

  // Drops a mote from the state (marginalisation: its rows and columns go, the rest of P is untouched;
  // later motes move up by one block). O(n^2). Returns false if `id` is not in the state. What the mote's
  // updates did to the robot and the other motes stays: the EKF cannot take them back.
  bool remove_mote(std::uint16_t id);
  // The robot's pose found anew (robot_relocaliser.hpp): mean and covariance of x, y, theta replaced, and their
  // cross-covariances with every other state (motes, bias, calibration) set to zero, as the new pose was not
  // estimated from this filter's pose. The rest of P is untouched, so P stays PSD (block diagonal in the pose).
  void reset_pose(const common::Pose2D& pose, const Eigen::Matrix3d& cov);

  // Kalman update; rejected (state untouched) if y^2/S > gate_nis (gate_nis <= 0 disables gating).
  UpdateOutcome update(std::uint16_t id, const ScalarMeasurement& m, double gate_nis);
  // H P H^T of that measurement, without updating. O(1).
  double predicted_variance(std::uint16_t id, const ScalarMeasurement& m) const;
  // A direct measurement of the robot's heading (a compass): innovation z - theta (wrapped by the caller),
  // variance R. Same gating and covariance update as a range; H touches the heading only, so v = P e_theta.
  UpdateOutcome update_heading(double innovation, double variance, double gate_nis);
  // Adds `variance` to the heading's (its cross-covariances kept: P stays positive semi-definite): the heading
  // is found less certain than the filter had it (RangeOnlySlam::observe_heading says when).
  void inflate_heading_variance(double variance) { P_(2, 2) += variance; }

  bool has_mote(std::uint16_t id) const { return index_.count(id) != 0; }
  std::size_t mote_count() const { return index_.size(); }
  std::size_t dimension() const { return dim_; }
  common::Pose2D pose() const { return {mu_(0), mu_(1), mu_(2)}; }
  Eigen::Vector2d robot_xy() const { return mu_.head<2>(); }
  Eigen::Matrix3d pose_cov() const { return P_.topLeftCorner<3, 3>(); }
  OdometryBiasEstimate odometry_bias() const;
  SensorCalibrationEstimate calibration() const;
  bool estimates_calibration() const { return calibration_index_[0] >= 0 || calibration_index_[1] >= 0; }
  // Size of the robot block: 3, plus one per estimated bias state. Motes start at this index.
  std::size_t robot_dimension() const { return static_cast<std::size_t>(robot_dim_); }
  Eigen::Vector2d mote_mean(std::uint16_t id) const;
  Eigen::Matrix2d mote_cov(std::uint16_t id) const;
  Eigen::Matrix<double, 2, 3> mote_pose_cross_cov(std::uint16_t id) const;
  // cov(m - p_robot): what the measurement actually depends on.
  Eigen::Matrix2d relative_cov(std::uint16_t id) const;
  // cov(m - p_robot, (c1, c2)) and cov((c1, c2)): zero rows and columns for a state not estimated.
  Eigen::Matrix2d relative_calibration_cov(std::uint16_t id) const;
  Eigen::Matrix2d calibration_cov() const;
  // Mote ids in join order (the order of their blocks in the state).
  const std::vector<std::uint16_t>& mote_ids() const { return order_; }
  // Views of the live state (for tests and diagnostics).
  Eigen::Ref<const Eigen::VectorXd> mean() const { return mu_.head(static_cast<Eigen::Index>(dim_)); }
  Eigen::Ref<const Eigen::MatrixXd> covariance() const {
    return P_.topLeftCorner(static_cast<Eigen::Index>(dim_), static_cast<Eigen::Index>(dim_));
  }

 private:
  Eigen::Index offset_of(std::uint16_t id) const;
  // The Kalman step shared by every scalar update: v = P H^T, s = H P H^T + R.
  UpdateOutcome apply_scalar(const Eigen::VectorXd& v, double s, double innovation, double gate_nis);
  void reserve(std::size_t dim);
  OdometryBias bias_mean() const;

  MotionNoise noise_;
  Eigen::VectorXd mu_;     // capacity-sized; entries >= dim_ are unused
  Eigen::MatrixXd P_;      // capacity x capacity; the live block is the top-left dim_ x dim_
  Eigen::Index curvature_index_ = -1;  // where b lives in the state; -1: not estimated
  Eigen::Index turn_scale_index_ = -1;  // where s lives; -1: not estimated
  std::array<Eigen::Index, 2> calibration_index_{-1, -1};  // where the calibration states live; -1: not estimated
  Eigen::Index robot_dim_ = 3;
  Eigen::Index block_ = 2;          // state entries per mote: 2, or 3 with a shadowing state
  double shadowing_prior_var_ = 0.0;
  std::size_t dim_ = 3;
  std::map<std::uint16_t, Eigen::Index> index_;  // ordered: no hash order can leak into outputs
  std::vector<std::uint16_t> order_;
};

}  // namespace smartobj::core::slam
