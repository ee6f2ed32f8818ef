#include "core/slam/correlated_shadowing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/common/rng.hpp"

namespace smartobj::core::slam {
namespace {

// The scalar Kalman filter's prediction-error decomposition must be the exact log-density of the residuals
// under AR(1) shadowing plus independent noise: compare with the dense Gaussian over the whole sequence.
TEST(CorrelatedShadowing, PredictionErrorDecompositionIsTheExactGaussianLikelihood) {
  const double sigma_s = 4.0, sigma_v = 2.0;
  common::Rng rng(3);
  const int n = 40;
  std::vector<double> rho(n, 0.0), e(n);
  for (int k = 1; k < n; ++k) rho[k] = std::exp(-rng.uniform(0.0, 0.6) / 2.0);  // 0-0.6 m moved, 2 m decorrelation
  for (int k = 0; k < n; ++k) e[k] = rng.normal(0.0, 5.0);

  // Dense: Cov(s_i, s_j) = sigma_s^2 prod_{k=i+1..j} rho_k, plus sigma_v^2 on the diagonal.
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < n; ++i) {
    double r = 1.0;
    for (int j = i; j < n; ++j) {
      if (j > i) r *= rho[j];
      c(i, j) = c(j, i) = sigma_s * sigma_s * r + (i == j ? sigma_v * sigma_v : 0.0);
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(c);
  const Eigen::VectorXd ev = Eigen::Map<const Eigen::VectorXd>(e.data(), n);
  const Eigen::VectorXd w = llt.matrixL().solve(ev);
  double log_det = 0.0;
  for (int i = 0; i < n; ++i) log_det += 2.0 * std::log(llt.matrixL()(i, i));
  const double dense = -0.5 * w.squaredNorm() - 0.5 * log_det - 0.5 * n * std::log(2.0 * std::numbers::pi);

  ShadowingVariance var(sigma_s, sigma_v);
  double mu = 0.0, sequential = 0.0;
  for (int k = 0; k < n; ++k) {
    if (k > 0) {
      var.predict(rho[k]);
      mu *= rho[k];
    }
    const double s = var.innovation_variance(), nu = e[k] - mu;
    sequential += -0.5 * nu * nu / s - 0.5 * std::log(2.0 * std::numbers::pi * s);
    mu += var.gain() * nu;
    var.update();
  }
  EXPECT_NEAR(sequential, dense, 1e-9 * std::abs(dense));
}

TEST(CorrelatedShadowing, IndependentPacketsKeepThePriorVariance) {
  ShadowingVariance var(4.0, 2.0);
  EXPECT_DOUBLE_EQ(var.innovation_variance(), 20.0);
  var.update();
  var.predict(0.0);  // a fresh link: nothing carried over
  EXPECT_DOUBLE_EQ(var.variance(), 16.0);
  var.update();
  var.predict(1.0);  // the same place again: only the independent noise is new
  EXPECT_DOUBLE_EQ(var.variance(), 16.0 * 4.0 / 20.0);
}

}  // namespace
}  // namespace smartobj::core::slam
