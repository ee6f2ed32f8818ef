// Every analytic Jacobian of the filter against central differences (STYLE.md: as GTSAM does).
#include <gtest/gtest.h>

#include <tuple>

#include <Eigen/Core>

#include "core/common/pose2d.hpp"
#include "core/slam/measurement_model.hpp"
#include "core/slam/motion_model.hpp"

namespace smartobj::core::slam {
namespace {

Eigen::Vector3d pose_diff(const common::Pose2D& a, const common::Pose2D& b) {
  return {a.x - b.x, a.y - b.y, common::wrap_angle(a.theta - b.theta)};
}

TEST(MotionJacobians, MatchNumericalDerivatives) {
  const double h = 1e-6;
  for (const auto& [pose, d, dth] : {std::tuple{common::Pose2D{1, 2, 0.3}, 0.05, 0.02},
                                     std::tuple{common::Pose2D{-3, 0.5, 3.1}, 0.2, -0.4},
                                     std::tuple{common::Pose2D{0, 0, -1.7}, 0.0, 0.1}}) {
    const MotionJacobians j = motion_jacobians(pose, d, dth);
    Eigen::Matrix3d fx;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e(k) = h;
      const common::Pose2D p1{pose.x + e(0), pose.y + e(1), pose.theta + e(2)};
      const common::Pose2D p0{pose.x - e(0), pose.y - e(1), pose.theta - e(2)};
      fx.col(k) = pose_diff(apply_odometry(p1, d, dth), apply_odometry(p0, d, dth)) / (2 * h);
    }
    Eigen::Matrix<double, 3, 2> fu;
    fu.col(0) = pose_diff(apply_odometry(pose, d + h, dth), apply_odometry(pose, d - h, dth)) / (2 * h);
    fu.col(1) = pose_diff(apply_odometry(pose, d, dth + h), apply_odometry(pose, d, dth - h)) / (2 * h);
    EXPECT_TRUE(j.f_x.isApprox(fx, 1e-6)) << j.f_x << "\n vs \n" << fx;
    EXPECT_LT((j.f_u - fu).norm(), 1e-7) << j.f_u << "\n vs \n" << fu;
  }
}

TEST(MotionModel, NoiseGrowsWithDistanceAndRotation) {
  const MotionNoise n;
  const Eigen::Matrix2d q1 = odometry_noise(n, 0.1, 0.0), q2 = odometry_noise(n, 0.2, 0.0);
  EXPECT_NEAR(q2(0, 0) - n.d_var_floor, 2 * (q1(0, 0) - n.d_var_floor), 1e-15);
  EXPECT_GT(odometry_noise(n, 0.0, 0.5)(1, 1), odometry_noise(n, 0.0, 0.1)(1, 1));
  EXPECT_GT(odometry_noise(n, 0.0, 0.0)(0, 0), 0.0);  // PD floor
}

class MeasurementJacobians : public ::testing::TestWithParam<MeasurementDomain> {};

TEST_P(MeasurementJacobians, MatchNumericalDerivatives) {
  const MeasurementDomain dom = GetParam();
  ranging::PathLossModel model;
  model.n_p = 2.3;
  const double h = 1e-6;
  for (const auto& [r, m] : {std::pair{Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 4)},
                             std::pair{Eigen::Vector2d(1.5, -2), Eigen::Vector2d(1.2, -1.1)},
                             std::pair{Eigen::Vector2d(10, 10), Eigen::Vector2d(2, 17)}}) {
    const MeasurementPrediction p = predict_measurement(dom, r, m, model);
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e(k) = h;
      const double dr = (predict_measurement(dom, r + e, m, model).h - predict_measurement(dom, r - e, m, model).h) / (2 * h);
      const double dm = (predict_measurement(dom, r, m + e, model).h - predict_measurement(dom, r, m - e, model).h) / (2 * h);
      EXPECT_NEAR(p.d_robot(k), dr, 1e-6 * std::max(1.0, std::abs(dr)));
      EXPECT_NEAR(p.d_mote(k), dm, 1e-6 * std::max(1.0, std::abs(dm)));
    }
    // Hessian w.r.t. delta = m - r, numerically from the analytic gradient.
    const Eigen::Matrix2d hs = measurement_hessian(dom, m - r, model);
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e(k) = 1e-5;
      const Eigen::Vector2d g = (predict_measurement(dom, r, m + e, model).d_mote -
                                 predict_measurement(dom, r, m - e, model).d_mote) / 2e-5;
      EXPECT_LT((hs.col(k) - g).norm(), 1e-5 * std::max(1.0, g.norm()));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothDomains, MeasurementJacobians,
                         ::testing::Values(MeasurementDomain::kRange, MeasurementDomain::kDb),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace smartobj::core::slam

namespace smartobj::core::slam {
namespace {

TEST(BearingJacobian, MatchesNumericalDerivatives) {
  const double h = 1e-6;
  for (const auto& [r, th, m] : {std::tuple{Eigen::Vector2d(0, 0), 0.3, Eigen::Vector2d(3, 4)},
                                 std::tuple{Eigen::Vector2d(1.5, -2), 3.0, Eigen::Vector2d(1.2, -1.1)},
                                 std::tuple{Eigen::Vector2d(10, 10), -2.5, Eigen::Vector2d(2, 17)}}) {
    const MeasurementPrediction p = predict_bearing(r, th, m);
    auto diff = [](double a, double b) { return common::wrap_angle(a - b); };
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e(k) = h;
      const double dr = diff(predict_bearing(r + e, th, m).h, predict_bearing(r - e, th, m).h) / (2 * h);
      const double dm = diff(predict_bearing(r, th, m + e).h, predict_bearing(r, th, m - e).h) / (2 * h);
      EXPECT_NEAR(p.d_robot(k), dr, 1e-6);
      EXPECT_NEAR(p.d_mote(k), dm, 1e-6);
    }
    const double dt = diff(predict_bearing(r, th + h, m).h, predict_bearing(r, th - h, m).h) / (2 * h);
    EXPECT_NEAR(p.d_theta, dt, 1e-6);
  }
}

}  // namespace
}  // namespace smartobj::core::slam

#include <random>

#include <Eigen/Cholesky>

namespace smartobj::core::slam {
namespace {

// h = (1 + s) |delta| + b, a range sensor's reading with its scale and bias states.
double scaled_range(const Eigen::Vector4d& x) { return (1.0 + x(2)) * x.head<2>().norm() + x(3); }

TEST(SecondOrderWithCalibration, WithoutCalibrationUncertaintyIsTheGeometricTerm) {
  const Eigen::Vector2d delta(12.0, -5.0);
  Eigen::Matrix2d cov;
  cov << 2.0, 0.3, 0.3, 1.0;
  const ranging::PathLossModel model;
  const SecondOrderTerms geometric = second_order_terms(MeasurementDomain::kRange, delta, cov, model);
  const SecondOrderTerms joint = second_order_terms(measurement_hessian(MeasurementDomain::kRange, delta, model),
                                                    delta.normalized(), {1.0, 0.0}, cov, Eigen::Matrix2d::Zero(),
                                                    Eigen::Matrix2d::Zero());
  EXPECT_NEAR(joint.mean, geometric.mean, 1e-12);
  EXPECT_NEAR(joint.variance, geometric.variance, 1e-12);
}

// A far mote whose distance is correlated with the scale state, as it is after it joins: the mean of the
// reading over the joint Gaussian is h(mean) plus the second-order term, the scale-distance product's
// share included (it is most of it here).
TEST(SecondOrderWithCalibration, MeanMatchesSampledScaledRange) {
  const Eigen::Vector4d mean(30.0, 5.0, 0.0, 0.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p.topLeftCorner<2, 2>() << 4.0, 0.0, 0.0, 9.0;
  p(2, 2) = 0.01;
  p(0, 2) = p(2, 0) = 0.15;
  p(3, 3) = 0.25;
  const Eigen::Matrix4d l = p.llt().matrixL();
  std::mt19937_64 gen(7);
  std::normal_distribution<double> normal;
  double sum = 0.0;
  constexpr int kSamples = 200'000;
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::Vector4d w(normal(gen), normal(gen), normal(gen), normal(gen));
    sum += scaled_range(mean + l * w);
  }
  const double sampled = sum / kSamples - scaled_range(mean);
  const Eigen::Vector2d delta = mean.head<2>();
  const SecondOrderTerms so = second_order_terms(
      measurement_hessian(MeasurementDomain::kRange, delta, {}), delta.normalized(), {1.0, 0.0},
      p.topLeftCorner<2, 2>(), p.block<2, 2>(0, 2), p.block<2, 2>(2, 2));
  // The sampled mean's standard error is about 0.008 m; the cross term alone is u^T cov(delta, s) = 0.148 m.
  EXPECT_NEAR(so.mean, sampled, 0.03) << "sampled " << sampled;
  EXPECT_GT(so.mean, 0.2);
}

}  // namespace
}  // namespace smartobj::core::slam
