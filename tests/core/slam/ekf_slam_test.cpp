#include "core/slam/ekf_slam.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/common/rng.hpp"
#include "core/slam/measurement_model.hpp"

namespace smartobj::core::slam {
namespace {

using common::Time;

EkfSlam make_filter_with_motes(int motes) {
  EkfSlam ekf({0, 0, 0}, Eigen::Matrix3d::Identity() * 1e-4, MotionNoise{});
  for (int i = 0; i < 5; ++i) ekf.predict({Time::ms(100 * (i + 1)), 0.1, 0.05});
  for (int i = 0; i < motes; ++i) {
    Eigen::Matrix2d c;
    c << 0.5 + 0.1 * i, 0.1, 0.1, 0.3;
    ekf.add_mote(static_cast<std::uint16_t>(10 + i), Eigen::Vector2d(2.0 + i, 3.0 - 0.5 * i), c);
    ekf.predict({Time::ms(600 + 100 * i), 0.2, -0.1});
  }
  return ekf;
}

TEST(EkfSlam, PredictMatchesDenseLinearisation) {
  EkfSlam ekf = make_filter_with_motes(3);
  const Eigen::MatrixXd p0 = ekf.covariance();
  const common::Pose2D pose = ekf.pose();
  const ports::OdometryIncrement u{Time::s(5), 0.3, 0.2};
  ekf.predict(u);
  const auto n = p0.rows();
  Eigen::MatrixXd f = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, 2);
  const MotionJacobians j = motion_jacobians(pose, 0.3, 0.2);
  f.topLeftCorner<3, 3>() = j.f_x;
  g.topRows<3>() = j.f_u;
  const Eigen::MatrixXd expected = f * p0 * f.transpose() + g * odometry_noise(MotionNoise{}, 0.3, 0.2) * g.transpose();
  EXPECT_LT((ekf.covariance() - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(EkfSlam, SparseUpdateMatchesDenseJosephForm) {
  EkfSlam ekf = make_filter_with_motes(4);
  const Eigen::MatrixXd p0 = ekf.covariance();
  const Eigen::VectorXd x0 = ekf.mean();
  const auto pred = predict_db(ekf.robot_xy(), ekf.mote_mean(12), ranging::PathLossModel{});
  ScalarMeasurement m{1.5, 16.0, pred.d_robot, pred.d_mote};
  ASSERT_TRUE(ekf.update(12, m, 0.0).applied);
  const auto n = p0.rows();
  Eigen::RowVectorXd h = Eigen::RowVectorXd::Zero(n);
  h(0) = m.d_robot(0);
  h(1) = m.d_robot(1);
  h(3 + 2 * 2) = m.d_mote(0);
  h(3 + 2 * 2 + 1) = m.d_mote(1);
  const double s = (h * p0 * h.transpose())(0, 0) + 16.0;
  const Eigen::VectorXd k = p0 * h.transpose() / s;
  const Eigen::MatrixXd ikh = Eigen::MatrixXd::Identity(n, n) - k * h;
  const Eigen::MatrixXd joseph = ikh * p0 * ikh.transpose() + 16.0 * k * k.transpose();
  EXPECT_LT((ekf.covariance() - joseph).cwiseAbs().maxCoeff(), 1e-12);
  Eigen::VectorXd x1 = x0 + k * 1.5;
  x1(2) = common::wrap_angle(x1(2));
  EXPECT_LT((ekf.mean() - x1).cwiseAbs().maxCoeff(), 1e-12);
}

// A heading measurement is the dense Joseph update with H = e_theta; through the cross-covariances it moves
// the position and the motes as well, and the gate refuses one too far from the estimate.
TEST(EkfSlam, HeadingUpdateMatchesDenseJosephFormAndIsGated) {
  EkfSlam ekf = make_filter_with_motes(3);
  const Eigen::MatrixXd p0 = ekf.covariance();
  const Eigen::VectorXd x0 = ekf.mean();
  const auto n = p0.rows();
  const double r = 0.01 * 0.01, innovation = 0.004;
  ASSERT_TRUE(ekf.update_heading(innovation, r, 9.0).applied);
  Eigen::RowVectorXd h = Eigen::RowVectorXd::Zero(n);
  h(2) = 1.0;
  const double s = p0(2, 2) + r;
  const Eigen::VectorXd k = p0 * h.transpose() / s;
  const Eigen::MatrixXd ikh = Eigen::MatrixXd::Identity(n, n) - k * h;
  const Eigen::MatrixXd joseph = ikh * p0 * ikh.transpose() + r * k * k.transpose();
  EXPECT_LT((ekf.covariance() - joseph).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((ekf.mean() - (x0 + k * innovation)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NE(ekf.mean()(0), x0(0));  // the position moved with the heading
  EXPECT_LT(ekf.covariance()(2, 2), p0(2, 2));
  EXPECT_EQ(ekf.covariance(), ekf.covariance().transpose());

  const Eigen::VectorXd x1 = ekf.mean();
  const double far = 4.0 * std::sqrt(ekf.covariance()(2, 2) + r);  // NIS 16 > 9
  const UpdateOutcome refused = ekf.update_heading(far, r, 9.0);
  EXPECT_FALSE(refused.applied);
  EXPECT_NEAR(refused.nis, 16.0, 1e-9);
  EXPECT_EQ(ekf.mean(), x1);
}

TEST(EkfSlam, CovarianceStaysExactlySymmetricAndPositiveDefinite) {
  EkfSlam ekf = make_filter_with_motes(6);
  common::Rng rng(5);
  for (int step = 0; step < 2000; ++step) {
    ekf.predict({Time::ms(2000 + step * 100), 0.04, 0.01});
    const auto id = static_cast<std::uint16_t>(10 + step % 6);
    const auto pred = predict_range(ekf.robot_xy(), ekf.mote_mean(id));
    // Very precise ranges stress the covariance update the most.
    ekf.update(id, {rng.normal(0.0, 0.01), 1e-4, pred.d_robot, pred.d_mote}, 0.0);
  }
  const Eigen::MatrixXd p = ekf.covariance();
  EXPECT_EQ((p - p.transpose()).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(p);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

TEST(EkfSlam, GateRejectsOutlierAndLeavesStateUntouched) {
  EkfSlam ekf = make_filter_with_motes(2);
  const Eigen::VectorXd x0 = ekf.mean();
  const auto pred = predict_range(ekf.robot_xy(), ekf.mote_mean(10));
  const UpdateOutcome out = ekf.update(10, {50.0, 0.25, pred.d_robot, pred.d_mote}, 9.0);
  EXPECT_FALSE(out.applied);
  EXPECT_GT(out.nis, 9.0);
  EXPECT_EQ(ekf.mean(), x0);
}

TEST(EkfSlam, JoiningCopiesRobotCrossCovariance) {
  EkfSlam ekf = make_filter_with_motes(1);
  Eigen::Matrix2d off = Eigen::Matrix2d::Identity() * 0.3;
  ASSERT_TRUE(ekf.add_mote(99, {5, 5}, off));
  EXPECT_FALSE(ekf.add_mote(99, {5, 5}, off));
  const Eigen::MatrixXd p = ekf.covariance();
  const auto j = static_cast<Eigen::Index>(ekf.dimension()) - 2;
  EXPECT_TRUE(p.block(j, 0, 2, 3).isApprox(p.block(0, 0, 2, 3)));
  EXPECT_TRUE(ekf.mote_cov(99).isApprox(p.topLeftCorner<2, 2>() + off));
  EXPECT_TRUE(p.block(j, 3, 2, 2).isApprox(p.block(0, 3, 2, 2)));  // correlation with the earlier mote
}

}  // namespace
}  // namespace smartobj::core::slam

namespace smartobj::core::slam {
namespace {

TEST(EkfSlam, RemovingAMoteMarginalisesItOut) {
  EkfSlam ekf = make_filter_with_motes(3);  // motes 10, 11, 12
  const Eigen::VectorXd mu = ekf.mean();
  const Eigen::MatrixXd p = ekf.covariance();
  ASSERT_TRUE(ekf.remove_mote(11));
  EXPECT_FALSE(ekf.remove_mote(11));
  EXPECT_FALSE(ekf.has_mote(11));
  EXPECT_EQ(ekf.dimension(), 7u);
  EXPECT_EQ(ekf.mote_ids(), (std::vector<std::uint16_t>{10, 12}));
  // Marginal of a Gaussian: delete the mote's rows and columns (state indices 5 and 6), nothing else.
  const std::vector<int> keep = {0, 1, 2, 3, 4, 7, 8};
  for (std::size_t r = 0; r < keep.size(); ++r) {
    EXPECT_EQ(ekf.mean()(static_cast<Eigen::Index>(r)), mu(keep[r]));
    for (std::size_t c = 0; c < keep.size(); ++c)
      EXPECT_EQ(ekf.covariance()(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)), p(keep[r], keep[c]));
  }
  EXPECT_EQ(ekf.mote_mean(12), mu.segment<2>(7));
  // The freed slot is reused cleanly: a mote joining now sees no stale covariance.
  ASSERT_TRUE(ekf.add_mote(11, Eigen::Vector2d(1, 1), Eigen::Matrix2d::Identity()));
  EXPECT_EQ(ekf.mote_ids(), (std::vector<std::uint16_t>{10, 12, 11}));
  const Eigen::Matrix2d joined = ekf.pose_cov().topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity();
  EXPECT_EQ(ekf.mote_cov(11), joined);
  const Eigen::Matrix<double, 2, 3> cross = p.block<2, 3>(7, 0);
  EXPECT_EQ(ekf.mote_pose_cross_cov(12), cross);
}

// A map too large for the caches takes another path through the update (upper triangle, mirrored): its
// covariance must be what the Joseph form gives entry by entry, to the bit, and stay exactly symmetric.
TEST(EkfSlam, LargeMapUpdateIsTheJosephFormToTheBit) {
  constexpr int kMotes = 760;  // 1523 states: past the size where the update mirrors its upper triangle
  EkfSlam ekf({0, 0, 0}, Eigen::Matrix3d::Identity() * 1e-4, MotionNoise{});
  common::Rng rng(5);
  for (int i = 0; i < kMotes; ++i) {
    ekf.add_mote(static_cast<std::uint16_t>(i), {rng.uniform(-50, 50), rng.uniform(-50, 50)},
                 Eigen::Matrix2d::Identity() * 0.5);
    ekf.predict({Time::ms(i), 0.01, 0.001});
  }
  const std::uint16_t id = 321;
  const Eigen::Index j = 3 + 2 * id;  // robot x, y, theta, then two states per mote in the order added
  ASSERT_EQ(ekf.mote_mean(id), ekf.mean().segment<2>(j));
  const Eigen::MatrixXd p = ekf.covariance();
  const auto pred = predict_db(ekf.robot_xy(), ekf.mote_mean(id), ranging::PathLossModel{});
  const ScalarMeasurement m{0.5, 16.0, pred.d_robot, pred.d_mote};
  ASSERT_TRUE(ekf.update(id, m, 0.0).applied);

  // The update's own arithmetic, in its order: v = P H^T, s = H P H^T + R, k = v / s, w = sqrt(s) k.
  const double hx = m.d_robot(0), hy = m.d_robot(1), hmx = m.d_mote(0), hmy = m.d_mote(1), ht = m.d_theta;
  const Eigen::VectorXd v = p.col(0) * hx + p.col(1) * hy + p.col(j) * hmx + p.col(j + 1) * hmy;
  const double s = hx * v(0) + hy * v(1) + ht * v(2) + hmx * v(j) + hmy * v(j + 1) + m.variance;
  const Eigen::VectorXd k = v / s;
  const Eigen::VectorXd w = std::sqrt(s) * k;
  const Eigen::Ref<const Eigen::MatrixXd> after = ekf.covariance();
  const Eigen::Index n = p.rows();
  Eigen::Index mismatches = 0, asymmetric = 0;
  for (Eigen::Index c = 0; c < n; ++c)
    for (Eigen::Index r = 0; r < n; ++r) {
      mismatches += after(r, c) != p(r, c) + (w(r) * w(c) - (k(r) * v(c) + v(r) * k(c))) ? 1 : 0;
      asymmetric += after(r, c) != after(c, r) ? 1 : 0;
    }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(asymmetric, 0);
}

}  // namespace
}  // namespace smartobj::core::slam
