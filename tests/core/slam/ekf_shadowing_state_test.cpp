// The EKF's per-mote shadowing states (RangeOnlySlamConfig::track_shadowing): their AR(1) prediction, the
// tracked RSSI update and marginalisation, each against the dense formula.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/slam/ekf_slam.hpp"
#include "core/slam/measurement_model.hpp"

namespace smartobj::core::slam {
namespace {

using common::Time;

constexpr double kSigmaDb = 4.0;

EkfSlam make_tracked_filter(int motes) {
  EkfSlam ekf({0, 0, 0}, Eigen::Matrix3d::Identity() * 1e-4, MotionNoise{}, {}, kSigmaDb);
  for (int i = 0; i < 5; ++i) ekf.predict({Time::ms(100 * (i + 1)), 0.1, 0.05});
  for (int i = 0; i < motes; ++i) {
    Eigen::Matrix2d c;
    c << 0.5 + 0.1 * i, 0.1, 0.1, 0.3;
    ekf.add_mote(static_cast<std::uint16_t>(10 + i), Eigen::Vector2d(2.0 + i, 3.0 - 0.5 * i), c,
                 {0.5 * i, 3.0 + i, Eigen::Vector2d(0.2, -0.1 * i)});
    ekf.predict({Time::ms(600 + 100 * i), 0.2, -0.1});
  }
  return ekf;
}

TEST(EkfShadowingState, JoinPutsTheShadowingAfterTheMoteIndependentOfTheRobot) {
  EkfSlam ekf = make_tracked_filter(2);
  ASSERT_TRUE(ekf.has_shadowing_states());
  EXPECT_EQ(ekf.dimension(), 3u + 2u * 3u);
  EXPECT_DOUBLE_EQ(ekf.shadowing_mean(11), 0.5);
  const Eigen::MatrixXd p = ekf.covariance();
  EXPECT_DOUBLE_EQ(p(8, 8), 4.0);      // mote 11's shadowing variance
  EXPECT_DOUBLE_EQ(p(6, 8), 0.2);      // and its covariance with that mote's offset
  EXPECT_DOUBLE_EQ(p(7, 8), -0.1);
  EXPECT_EQ(p(5, 8), 0.0);            // mote 10's shadowing against mote 11's: separate links
  EXPECT_EQ(p(0, 8), 0.0);            // and the robot's x: the pose never enters a shadowing prediction
  EXPECT_TRUE(p.isApprox(p.transpose(), 0.0));
}

TEST(EkfShadowingState, PredictionIsTheAr1Step) {
  EkfSlam ekf = make_tracked_filter(3);
  const Eigen::MatrixXd p0 = ekf.covariance();
  const Eigen::VectorXd x0 = ekf.mean();
  const double rho = 0.8;
  ekf.predict_shadowing(11, rho);
  const auto n = p0.rows();
  const Eigen::Index s = 3 + 3 + 2;
  Eigen::MatrixXd f = Eigen::MatrixXd::Identity(n, n);
  f(s, s) = rho;
  Eigen::MatrixXd expected = f * p0 * f.transpose();
  expected(s, s) += (1 - rho * rho) * kSigmaDb * kSigmaDb;
  EXPECT_LT((ekf.covariance() - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(ekf.mean()(s), rho * x0(s));
}

TEST(EkfShadowingState, TrackedUpdateMatchesDenseJosephForm) {
  EkfSlam ekf = make_tracked_filter(3);
  const Eigen::MatrixXd p0 = ekf.covariance();
  const auto pred = predict_db(ekf.robot_xy(), ekf.mote_mean(12), ranging::PathLossModel{});
  ScalarMeasurement m{1.5, 4.0, pred.d_robot, pred.d_mote};
  m.d_shadowing = 1.0;
  const auto n = p0.rows();
  Eigen::RowVectorXd h = Eigen::RowVectorXd::Zero(n);
  const Eigen::Index j = 3 + 3 * 2;
  h(0) = m.d_robot(0);
  h(1) = m.d_robot(1);
  h(j) = m.d_mote(0);
  h(j + 1) = m.d_mote(1);
  h(j + 2) = 1.0;
  EXPECT_NEAR(ekf.predicted_variance(12, m), (h * p0 * h.transpose())(0, 0), 1e-12);
  ASSERT_TRUE(ekf.update(12, m, 0.0).applied);
  const double s = (h * p0 * h.transpose())(0, 0) + 4.0;
  const Eigen::VectorXd k = p0 * h.transpose() / s;
  const Eigen::MatrixXd ikh = Eigen::MatrixXd::Identity(n, n) - k * h;
  const Eigen::MatrixXd joseph = ikh * p0 * ikh.transpose() + 4.0 * k * k.transpose();
  EXPECT_LT((ekf.covariance() - joseph).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(EkfShadowingState, RemovingAMoteDropsItsWholeBlock) {
  EkfSlam ekf = make_tracked_filter(3);
  const Eigen::MatrixXd full = ekf.covariance();
  ASSERT_TRUE(ekf.remove_mote(11));
  EXPECT_EQ(ekf.dimension(), 3u + 2u * 3u);
  const Eigen::MatrixXd p = ekf.covariance();
  EXPECT_EQ(p.topLeftCorner(6, 6), full.topLeftCorner(6, 6));
  EXPECT_EQ(p.block(6, 6, 3, 3), full.block(9, 9, 3, 3));
  EXPECT_EQ(p.block(0, 6, 6, 3), full.block(0, 9, 6, 3));
  EXPECT_DOUBLE_EQ(ekf.shadowing_mean(12), 1.0);
}

}  // namespace
}  // namespace smartobj::core::slam
