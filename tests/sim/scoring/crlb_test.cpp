#include "sim/scoring/crlb.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace smartobj::sim::scoring {
namespace {

TEST(Crlb, FourOrthogonalPositionsMatchClosedForm) {
  // Four positions at distance d on the axes: sum u u^T = 2 I, F = 2 b / d^2 I, RMS = d / sqrt(b).
  const double d = 3.0, sigma = 4.0, n = 2.0;
  const std::vector<core::common::Point2D> r = {{d, 0}, {-d, 0}, {0, d}, {0, -d}};
  const double b = std::pow(10 * n / (sigma * std::numbers::ln10), 2);
  EXPECT_NEAR(rss_crlb_rms(r, {0, 0}, sigma, n), d / std::sqrt(b), 1e-12);
}

TEST(Crlb, ScalesWithSigmaAndShrinksWithMoreMeasurements) {
  const std::vector<core::common::Point2D> r = {{1, 2}, {4, -1}, {-3, 0.5}};
  const double a = rss_crlb_rms(r, {0.5, 0.5}, 4.0, 2.0);
  EXPECT_NEAR(rss_crlb_rms(r, {0.5, 0.5}, 8.0, 2.0), 2 * a, 1e-12);
  std::vector<core::common::Point2D> r4;
  for (int i = 0; i < 4; ++i) r4.insert(r4.end(), r.begin(), r.end());
  EXPECT_NEAR(rss_crlb_rms(r4, {0.5, 0.5}, 4.0, 2.0), a / 2, 1e-12);
}

TEST(Crlb, CollinearDirectionsAreUnbounded) {
  const std::vector<core::common::Point2D> r = {{1, 0}, {2, 0}, {3, 0}};
  EXPECT_TRUE(std::isinf(rss_crlb_rms(r, {0, 0}, 4.0, 2.0)));
}

// Correlated shadowing: far-apart positions are independent, repeats of one place are one measurement,
// and a densely sampled path carries less information than its packet count says.
TEST(CrlbCorrelated, ReducesToPatwariWhenIndependentAndCountsRepeatsOnce) {
  const std::vector<core::common::Point2D> r = {{30, 20}, {-40, 10}, {-30, -50}, {45, -35}};
  const core::common::Point2D node{0.5, 0.5};
  EXPECT_NEAR(rss_crlb_rms_correlated(r, node, 4.0, 2.0, 0.0), rss_crlb_rms(r, node, 4.0, 2.0), 1e-12);
  EXPECT_NEAR(rss_crlb_rms_correlated(r, node, 4.0, 2.0, 0.5), rss_crlb_rms(r, node, 4.0, 2.0), 1e-9);
  std::vector<core::common::Point2D> repeated;
  for (const auto& p : r)
    for (int k = 0; k < 10; ++k) repeated.push_back(p);
  EXPECT_NEAR(rss_crlb_rms_correlated(repeated, node, 4.0, 2.0, 2.0), rss_crlb_rms_correlated(r, node, 4.0, 2.0, 2.0),
              1e-9);
  EXPECT_NEAR(rss_crlb_rms(repeated, node, 4.0, 2.0), rss_crlb_rms(r, node, 4.0, 2.0) / std::sqrt(10.0), 1e-9);
}

TEST(CrlbCorrelated, DenseSamplingIsWorthLessThanItsCount) {
  std::vector<core::common::Point2D> path;  // a 10 m square around the node, a packet every 0.4 m
  for (int i = 0; i < 100; ++i) {
    const double s = 0.4 * i, t = std::fmod(s, 10.0);
    const int side = static_cast<int>(s / 10.0);
    path.push_back(side == 0 ? core::common::Point2D{-5 + t, -5} : side == 1 ? core::common::Point2D{5, -5 + t}
                   : side == 2 ? core::common::Point2D{5 - t, 5} : core::common::Point2D{-5, 5 - t});
  }
  const core::common::Point2D node{1, 0.5};
  const double independent = rss_crlb_rms(path, node, 4.0, 2.0);
  const double correlated = rss_crlb_rms_correlated(path, node, 4.0, 2.0, 2.0);
  EXPECT_GT(correlated, 1.5 * independent);
  EXPECT_LT(correlated, std::sqrt(100.0) * independent);  // still better than a single packet's worth
}

}  // namespace
}  // namespace smartobj::sim::scoring
