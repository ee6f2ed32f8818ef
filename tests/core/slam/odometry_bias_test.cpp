// The odometry bias states (core/slam/odometry_bias.hpp): the biased motion model and its Jacobians, the
// bias a pair of mis-sized wheels gives, the EKF's prediction with the bias in the state, and that the
// filter learns a real bias from ranges and drifts less for it.
#include "core/slam/odometry_bias.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>
#include <utility>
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
  EXPECT_NEAR(ekf.pose().y, m.after.y, 1e-15);
  EXPECT_NEAR(ekf.pose().theta, m.after.theta, 1e-15);
  // Motes start after the robot block; their covariance did not change.
  EXPECT_EQ(ekf.covariance().bottomRightCorner(4, 4), p0.bottomRightCorner(4, 4));
}

TEST(OdometryBias, TurnScaleAloneSitsRightAfterThePoseAndMotesKeepTheirBlocks) {
  EkfSlam ekf({1, 2, 0.3}, Eigen::Matrix3d::Identity() * 1e-4, MotionNoise{}, {0.0, 0.01});
  ASSERT_EQ(ekf.robot_dimension(), 4u);
  ekf.predict({Time::ms(100), 0.1, 0.5});
  ekf.add_mote(7, {2.0, 1.0}, Eigen::Matrix2d::Identity() * 0.3);
  ekf.add_mote(8, {-1.0, 3.0}, Eigen::Matrix2d::Identity() * 0.2);
  ekf.predict({Time::ms(200), 0.2, 0.4});
  const MeasurementPrediction r = predict_range(ekf.robot_xy(), ekf.mote_mean(8));
  ekf.update(8, {0.3, 0.01, r.d_robot, r.d_mote, 0.0}, 0.0);
  const OdometryBiasEstimate bias = ekf.odometry_bias();
  EXPECT_EQ(bias.curvature_sigma_rad_per_m, 0.0);
  EXPECT_EQ(bias.mean.curvature_rad_per_m, 0.0);
  EXPECT_GT(bias.turn_scale_sigma, 0.0);
  ASSERT_NE(bias.mean.turn_scale, 0.0);
  EXPECT_EQ(ekf.mean()(3), bias.mean.turn_scale);
  // add_mote copied the pose's rows into the joining mote's, bias column included: cov(m, s) = cov(p, s).
  const Eigen::MatrixXd before = ekf.covariance();
  ekf.add_mote(9, {0.0, 0.0}, Eigen::Matrix2d::Identity());
  EXPECT_EQ(ekf.covariance()(8, 3), before(0, 3));
  EXPECT_EQ(ekf.covariance()(9, 3), before(1, 3));
  // Removing the first mote moves the next ones up by two and keeps the robot block, bias included.
  const Eigen::MatrixXd full = ekf.covariance();
  ASSERT_TRUE(ekf.remove_mote(7));
  EXPECT_EQ(ekf.dimension(), 8u);
  EXPECT_EQ(ekf.covariance().topLeftCorner(4, 4), full.topLeftCorner(4, 4));
  EXPECT_EQ(ekf.covariance().block(4, 4, 4, 4), full.block(6, 6, 4, 4));
  EXPECT_EQ(ekf.covariance().block(0, 4, 4, 4), full.block(0, 6, 4, 4));
}

struct DriftRun {
  double rms_error_m = 0.0;  // over the second lap
  OdometryBiasEstimate bias;
};

constexpr OdometryBias kTrueBias{-0.02, -0.01};

// Two laps of an 8 m square by a robot whose odometry bends 0.02 rad/m and whose turns fall 1 % short,
// among four surveyed motes heard at 2 Hz with 4 dB shadowing. Straight legs at 0.4 m/s show b; at each
// corner a spin and a quarter on the spot, as the mission's scans turn, shows s (a circle would show only
// b + s / radius).
DriftRun drive_biased_square(std::uint64_t seed, OdometryBiasPrior prior) {
  common::Rng noise = common::Rng::stream(seed, "test.noise");
  RangeOnlySlamConfig cfg;
  cfg.sigma_db = 4.0;
  cfg.bounds = {0, 0, 20, 20};
  cfg.odometry_bias = prior;
  common::Pose2D truth{14, 6, std::numbers::pi / 2};
  cfg.initial_pose = truth;
  RangeOnlySlam slam(cfg, common::Rng::stream(seed, "test.slam"));
  const std::vector<common::Point2D> motes = {{10, 10}, {10, 17}, {17.5, 11}, {3, 9}};
  for (std::size_t i = 0; i < motes.size(); ++i)
    slam.add_known_mote(static_cast<std::uint16_t>(i + 1), {motes[i].x, motes[i].y},
                        Eigen::Matrix2d::Identity() * 1e-4, Time::zero());
  std::vector<std::pair<double, double>> moves;  // true (distance, turn) per 0.1 s
  for (int side = 0; side < 8; ++side) {
    for (int k = 0; k < 200; ++k) moves.emplace_back(0.04, 0.0);
    for (int k = 0; k < 150; ++k) moves.emplace_back(0.0, std::numbers::pi / 60);  // a full spin, then 90 deg
  }
  const ranging::PathLossModel model;
  double sum_sq = 0.0;
  int counted = 0;
  for (std::size_t step = 1; step <= moves.size(); ++step) {
    const auto [d, dth] = moves[step - 1];
    truth = apply_odometry(truth, d, dth);
    const Eigen::Matrix2d q = odometry_noise(cfg.motion, d, dth);
    // The odometry the biased wheels report for this true motion (odometry_bias.hpp's model, inverted).
    const double reported_turn = (dth - kTrueBias.curvature_rad_per_m * d) / (1.0 + kTrueBias.turn_scale);
    const Time t = Time::ms(100 * static_cast<std::int64_t>(step));
    slam.predict({t, d + noise.normal(0, std::sqrt(q(0, 0))), reported_turn + noise.normal(0, std::sqrt(q(1, 1)))});
    if (2 * step > moves.size()) {
      sum_sq += std::pow(slam.pose().x - truth.x, 2) + std::pow(slam.pose().y - truth.y, 2);
      ++counted;
    }
    if (step % 5 != 0) continue;
    for (std::size_t i = 0; i < motes.size(); ++i) {
      const double dist = std::hypot(truth.x - motes[i].x, truth.y - motes[i].y);
      slam.observe({t, static_cast<std::uint16_t>(i + 1), model.expected_dbm(dist) + noise.normal(0, 4.0)});
    }
  }
  return {std::sqrt(sum_sq / counted), slam.odometry_bias()};
}

TEST(OdometryBias, FilterLearnsBothBiasesAndDriftsLess) {
  const int runs = 12;
  double with_bias = 0.0, without = 0.0, b_error = 0.0, s_error = 0.0, b_sigma = 0.0, s_sigma = 0.0;
  int inside_3_sigma = 0;
  for (int r = 0; r < runs; ++r) {
    const DriftRun b = drive_biased_square(static_cast<std::uint64_t>(r), {0.02, 0.02});
    const DriftRun n = drive_biased_square(static_cast<std::uint64_t>(r), {});
    with_bias += b.rms_error_m / runs;
    without += n.rms_error_m / runs;
    const double eb = std::abs(b.bias.mean.curvature_rad_per_m - kTrueBias.curvature_rad_per_m);
    const double es = std::abs(b.bias.mean.turn_scale - kTrueBias.turn_scale);
    b_error += eb / runs;
    s_error += es / runs;
    b_sigma += b.bias.curvature_sigma_rad_per_m / runs;
    s_sigma += b.bias.turn_scale_sigma / runs;
    inside_3_sigma += eb < 3.0 * b.bias.curvature_sigma_rad_per_m && es < 3.0 * b.bias.turn_scale_sigma;
  }
  std::printf("RMS position error, second lap: %.3f m with bias states, %.3f m without\n", with_bias, without);
  std::printf("b: mean error %.4f, sigma %.4f rad/m (truth %.3f); s: mean error %.4f, sigma %.4f (truth %.3f); "
              "both within 3 sigma in %d/%d\n",
              b_error, b_sigma, kTrueBias.curvature_rad_per_m, s_error, s_sigma, kTrueBias.turn_scale,
              inside_3_sigma, runs);
  EXPECT_LT(with_bias, 0.6 * without);
  EXPECT_GE(inside_3_sigma, runs - 1);
  // Learned, not just consistent: without learning the estimates stay at 0, 100 % of the bias off, with the
  // 0.02 prior sigmas. Measured: b off by 25 % with sigma 0.0054, s off by 55 % with sigma 0.0061.
  EXPECT_LT(b_sigma, 0.35 * 0.02);
  EXPECT_LT(s_sigma, 0.45 * 0.02);
  EXPECT_LT(b_error, 0.35 * std::abs(kTrueBias.curvature_rad_per_m));
  EXPECT_LT(s_error, 0.8 * std::abs(kTrueBias.turn_scale));
}

}  // namespace
}  // namespace smartobj::core::slam
