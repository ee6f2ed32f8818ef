// The odometry bias states (core/slam/odometry_bias.hpp): the biased motion model and its Jacobians, the
// bias a pair of mis-sized wheels gives, the EKF's prediction with the bias in the state, and that the
// filter learns a real bias from ranges and drifts less for it.
#include "core/slam/odometry_bias.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

#include <Eigen/Dense>

#include "core/common/rng.hpp"
#include "core/slam/ekf_slam.hpp"
#include "core/slam/measurement_model.hpp"
#include "core/slam/motion_model.hpp"
#include "core/slam/range_only_slam.hpp"

namespace smartobj::core::slam {
namespace {

using common::Time;

Eigen::Vector3d pose_diff(const common::Pose2D& a, const common::Pose2D& b) {
  return {a.x - b.x, a.y - b.y, common::wrap_angle(a.theta - b.theta)};
}

TEST(OdometryBias, ZeroBiasIsThePlainMotionModel) {
  const common::Pose2D pose{1, -2, 0.7};
  const BiasedMotion m = biased_motion(pose, 0.12, -0.05, {});
  const MotionJacobians j = motion_jacobians(pose, 0.12, -0.05);
  const common::Pose2D plain = apply_odometry(pose, 0.12, -0.05);
  EXPECT_EQ(m.after.x, plain.x);
  EXPECT_EQ(m.after.y, plain.y);
  EXPECT_EQ(m.after.theta, plain.theta);
  EXPECT_EQ(m.f_pose, j.f_x);
  EXPECT_EQ(m.f_noise, j.f_u);
}

TEST(OdometryBias, JacobiansMatchNumericalDerivatives) {
  const double h = 1e-6;
  const OdometryBias bias{-0.02, 0.03};
  for (const auto& [pose, d, dth] : {std::tuple{common::Pose2D{1, 2, 0.3}, 0.05, 0.02},
                                     std::tuple{common::Pose2D{-3, 0.5, 3.1}, 0.2, -0.4},
                                     std::tuple{common::Pose2D{0, 0, -1.7}, 0.0, 0.1}}) {
    const BiasedMotion m = biased_motion(pose, d, dth, bias);
    auto after = [&](const common::Pose2D& p, double dd, double dt, OdometryBias b) {
      return biased_motion(p, dd, dt, b).after;
    };
    Eigen::Matrix3d f_pose;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e(k) = h;
      f_pose.col(k) = pose_diff(after({pose.x + e(0), pose.y + e(1), pose.theta + e(2)}, d, dth, bias),
                                after({pose.x - e(0), pose.y - e(1), pose.theta - e(2)}, d, dth, bias)) / (2 * h);
    }
    Eigen::Matrix<double, 3, 2> f_bias, f_noise;
    f_bias.col(0) = pose_diff(after(pose, d, dth, {bias.curvature_rad_per_m + h, bias.turn_scale}),
                              after(pose, d, dth, {bias.curvature_rad_per_m - h, bias.turn_scale})) / (2 * h);
    f_bias.col(1) = pose_diff(after(pose, d, dth, {bias.curvature_rad_per_m, bias.turn_scale + h}),
                              after(pose, d, dth, {bias.curvature_rad_per_m, bias.turn_scale - h})) / (2 * h);
    f_noise.col(0) = pose_diff(after(pose, d + h, dth, bias), after(pose, d - h, dth, bias)) / (2 * h);
    f_noise.col(1) = pose_diff(after(pose, d, dth + h, bias), after(pose, d, dth - h, bias)) / (2 * h);
    EXPECT_LT((m.f_pose - f_pose).norm(), 1e-7) << m.f_pose << "\n vs \n" << f_pose;
    EXPECT_LT((m.f_bias - f_bias).norm(), 1e-7) << m.f_bias << "\n vs \n" << f_bias;
    EXPECT_LT((m.f_noise - f_noise).norm(), 1e-7) << m.f_noise << "\n vs \n" << f_noise;
  }
}

TEST(OdometryBias, WheelScalesGiveTheTrueHeadingChange) {
  // Wheels 0.3 % and -0.2 % off their nominal radius, wheel base 0.7 % long (scenario odometry_error).
  const double sl = 1.003, sr = 0.998, sb = 1.007, base = 0.33;
  const OdometryBias b = odometry_bias_of(sl, sr, sb, base);
  for (const auto& [dl, dr] : {std::pair{0.1, 0.1}, std::pair{-0.05, 0.05}, std::pair{0.02, 0.09}}) {
    const double d = 0.5 * (dl + dr), dth = (dr - dl) / base;  // what the odometry reports
    const double true_turn = (sr * dr - sl * dl) / (sb * base);
    EXPECT_NEAR((1.0 + b.turn_scale) * dth + b.curvature_rad_per_m * d, true_turn, 1e-15);
  }
}

TEST(OdometryBias, EkfPredictMatchesDenseLinearisationWithBiasStates) {
  EkfSlam ekf({0, 0, 0.4}, Eigen::Matrix3d::Identity() * 1e-4, MotionNoise{}, {0.02, 0.01});
  ASSERT_EQ(ekf.robot_dimension(), 5u);
  for (int i = 0; i < 5; ++i) ekf.predict({Time::ms(100 * (i + 1)), 0.1, 0.05});
  ekf.add_mote(7, {2.0, 1.0}, Eigen::Matrix2d::Identity() * 0.3);
  ekf.add_mote(8, {-1.0, 3.0}, Eigen::Matrix2d::Identity() * 0.2);
  for (int i = 0; i < 5; ++i) ekf.predict({Time::ms(600 + 100 * i), 0.2, -0.1});
  // A range update moves the bias through its correlation with the heading, so the test sees a bias != 0.
  const MeasurementPrediction r = predict_range(ekf.robot_xy(), ekf.mote_mean(7));
  ekf.update(7, {1.0 - r.h, 0.01, r.d_robot, r.d_mote, 0.0}, 0.0);
  const OdometryBiasEstimate bias = ekf.odometry_bias();
  ASSERT_NE(bias.mean.curvature_rad_per_m, 0.0);
  ASSERT_NE(bias.mean.turn_scale, 0.0);

  const Eigen::MatrixXd p0 = ekf.covariance();
  const common::Pose2D pose = ekf.pose();
  ekf.predict({Time::s(5), 0.3, 0.2});
  const BiasedMotion m = biased_motion(pose, 0.3, 0.2, bias.mean);
  const auto n = p0.rows();
  Eigen::MatrixXd f = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, 2);
  f.topLeftCorner<3, 3>() = m.f_pose;
  f.block<3, 2>(0, 3) = m.f_bias;
  g.topRows<3>() = m.f_noise;
  const Eigen::MatrixXd expected = f * p0 * f.transpose() + g * odometry_noise(MotionNoise{}, 0.3, 0.2) * g.transpose();
  EXPECT_LT((ekf.covariance() - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(ekf.pose().x, m.after.x, 1e-15);
  EXPECT_NEAR(ekf.pose().theta, m.after.theta, 1e-15);
  // Motes start after the robot block; their covariance did not change.
  EXPECT_EQ(ekf.covariance().bottomRightCorner(4, 4), p0.bottomRightCorner(4, 4));
}

struct DriftRun {
  double rms_error_m = 0.0;             // over the second lap
  double curvature_error_sigmas = 0.0;  // |estimate - truth| / sigma; 0 when not estimated
};

// A 4 m loop driven twice by a robot whose odometry bends 0.02 rad/m and turns 1 % short, among four
// surveyed motes heard at 2 Hz with 4 dB shadowing.
DriftRun drive_biased_loop(std::uint64_t seed, OdometryBiasPrior prior) {
  const OdometryBias truth_bias{-0.02, 0.01};
  common::Rng noise = common::Rng::stream(seed, "test.noise");
  RangeOnlySlamConfig cfg;
  cfg.sigma_db = 4.0;
  cfg.bounds = {0, 0, 20, 20};
  cfg.odometry_bias = prior;
  common::Pose2D truth{14, 10, std::numbers::pi / 2};
  cfg.initial_pose = truth;
  RangeOnlySlam slam(cfg, common::Rng::stream(seed, "test.slam"));
  const std::vector<common::Point2D> motes = {{10, 10}, {10, 17}, {17.5, 11}, {3, 9}};
  for (std::size_t i = 0; i < motes.size(); ++i)
    slam.add_known_mote(static_cast<std::uint16_t>(i + 1), {motes[i].x, motes[i].y},
                        Eigen::Matrix2d::Identity() * 1e-4, Time::zero());
  const ranging::PathLossModel model;
  const double v = 0.4, dt = 0.1, omega = v / 4.0;
  const int steps = static_cast<int>(2 * 2 * std::numbers::pi * 4.0 / (v * dt));
  double sum_sq = 0.0;
  int counted = 0;
  for (int step = 1; step <= steps; ++step) {
    const double d = v * dt, dth = omega * dt;
    truth = apply_odometry(truth, d, dth);
    const Eigen::Matrix2d q = odometry_noise(cfg.motion, d, dth);
    // The odometry the biased wheels report for this true motion (odometry_bias.hpp's model, inverted).
    const double reported_turn = (dth - truth_bias.curvature_rad_per_m * d) / (1.0 + truth_bias.turn_scale);
    const Time t = Time::ms(100 * step);
    slam.predict({t, d + noise.normal(0, std::sqrt(q(0, 0))), reported_turn + noise.normal(0, std::sqrt(q(1, 1)))});
    if (2 * step > steps) {
      sum_sq += std::pow(slam.pose().x - truth.x, 2) + std::pow(slam.pose().y - truth.y, 2);
      ++counted;
    }
    if (step % 5 != 0) continue;
    for (std::size_t i = 0; i < motes.size(); ++i) {
      const double dist = std::hypot(truth.x - motes[i].x, truth.y - motes[i].y);
      slam.observe({t, static_cast<std::uint16_t>(i + 1), model.expected_dbm(dist) + noise.normal(0, 4.0)});
    }
  }
  DriftRun r;
  r.rms_error_m = std::sqrt(sum_sq / counted);
  const OdometryBiasEstimate est = slam.odometry_bias();
  if (est.curvature_sigma_rad_per_m > 0.0)
    r.curvature_error_sigmas =
        std::abs(est.mean.curvature_rad_per_m - truth_bias.curvature_rad_per_m) / est.curvature_sigma_rad_per_m;
  return r;
}

TEST(OdometryBias, FilterLearnsTheBiasAndDriftsLess) {
  const int runs = 12;
  double with_bias = 0.0, without = 0.0;
  int inside_3_sigma = 0;
  for (int s = 0; s < runs; ++s) {
    const DriftRun b = drive_biased_loop(static_cast<std::uint64_t>(s), {0.02, 0.02});
    const DriftRun n = drive_biased_loop(static_cast<std::uint64_t>(s), {});
    with_bias += b.rms_error_m / runs;
    without += n.rms_error_m / runs;
    inside_3_sigma += b.curvature_error_sigmas < 3.0;
  }
  std::printf("mean RMS position error, second lap: %.3f m with bias states, %.3f m without; curvature within 3 sigma in %d/%d\n",
              with_bias, without, inside_3_sigma, runs);
  EXPECT_LT(with_bias, 0.6 * without);
  EXPECT_GE(inside_3_sigma, runs - 1);
}

}  // namespace
}  // namespace smartobj::core::slam
