// The range sensor models (core/ranging/range_sensor_model.hpp): each kind's likelihood is the density it
// claims to be, its derivatives match numerical ones, and the calibration enters the expected reading as
// documented.
#include "core/ranging/range_sensor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace smartobj::core::ranging {
namespace {

double integrate(auto f, double lo, double hi, int n = 200000) {
  const double h = (hi - lo) / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += f(lo + (i + 0.5) * h);
  return s * h;
}

TEST(RangeSensorModel, RssiIsGaussianInDbAboutEquationOne) {
  const RangeSensorModel m;  // rssi
  const PathLossModel pl;
  const CalibrationTable table = CalibrationTable::analytic(pl, 4.0);
  const double d = 5.0, z = -62.0, sigma = 4.0;
  const double e = z - pl.expected_dbm(d);
  EXPECT_NEAR(m.log_likelihood(z, d, pl, {}, sigma, table, 1.0),
              -0.5 * e * e / (sigma * sigma) - std::log(std::sqrt(2 * std::numbers::pi) * sigma), 1e-12);
  // An A offset shifts the expectation by that much; an n_p offset steepens it.
  EXPECT_NEAR(m.expected(d, pl, {.a_offset_db = 3.0}), pl.expected_dbm(d) + 3.0, 1e-12);
  EXPECT_NEAR(m.expected(d, pl, {.n_p_offset = 0.5}), pl.a_dbm - 25.0 * std::log10(d / pl.d0_m), 1e-12);
}

TEST(RangeSensorModel, GaussianRangeIsAMixtureThatIntegratesToOne) {
  RangeSensorModel m;
  m.kind = RangeSensorKind::kGaussianRange;
  m.sigma_m = 0.1;
  m.sigma_per_m = 0.01;
  m.outlier_probability = 0.05;
  const PathLossModel pl;
  const CalibrationTable unused = m.gaussian_table();
  const double d = 20.0, span = 100.0;
  auto density = [&](double z) { return std::exp(m.log_likelihood(z, d, pl, {}, 4.0, unused, span)); };
  EXPECT_NEAR(integrate(density, 0.0, span), 1.0, 1e-6);
  // Far from the expected range only the outlier floor is left.
  EXPECT_NEAR(m.log_likelihood(80.0, d, pl, {}, 4.0, unused, span), std::log(0.05 / span), 1e-12);
  // At the expected range: (1 - eps) times the Gaussian peak of sigma_m + sigma_per_m d, plus the floor.
  const double s = 0.1 + 0.01 * d;
  EXPECT_NEAR(density(d), 0.95 / (std::sqrt(2 * std::numbers::pi) * s) + 0.05 / span, 1e-9);
  EXPECT_NEAR(m.range_sigma(d, unused), s, 1e-12);
  // The table form of the sigma is the same line, held beyond its end.
  for (double x : {0.0, 3.0, 55.0, 900.0}) EXPECT_NEAR(m.gaussian_table().sigma_at(x), 0.1 + 0.01 * x, 1e-9);
}

TEST(RangeSensorModel, TableReadsItsSigmaOffTheTable) {
  RangeSensorModel m;
  m.kind = RangeSensorKind::kTable;
  m.outlier_probability = 0.0;
  const CalibrationTable table({{0.0, 0.05}, {10.0, 0.25}, {40.0, 1.0}});
  const PathLossModel pl;
  EXPECT_NEAR(m.range_sigma(5.0, table), 0.15, 1e-12);
  EXPECT_NEAR(m.range_sigma(60.0, table), 1.0, 1e-12);
  const double s = 0.15, e = 0.2;
  EXPECT_NEAR(m.log_likelihood(5.0 + e, 5.0, pl, {}, 4.0, table, 50.0),
              -0.5 * e * e / (s * s) - std::log(std::sqrt(2 * std::numbers::pi) * s), 1e-9);
}

TEST(RangeSensorModel, RangeCalibrationIsScaleAndBias) {
  RangeSensorModel m;
  m.kind = RangeSensorKind::kGaussianRange;
  m.scale = 0.01;
  m.bias_m = 0.1;
  const PathLossModel pl;
  EXPECT_NEAR(m.expected(30.0, pl, {.range_scale = 0.04, .range_bias_m = 0.2}), 1.05 * 30.0 + 0.3, 1e-12);
}

TEST(RangeSensorModel, DerivativesMatchNumericalOnes) {
  const PathLossModel pl;
  const double h = 1e-6;
  for (const RangeSensorKind kind : {RangeSensorKind::kRssi, RangeSensorKind::kGaussianRange, RangeSensorKind::kTable}) {
    RangeSensorModel m;
    m.kind = kind;
    const SensorCalibration cal{.range_scale = 0.03, .range_bias_m = -0.2, .a_offset_db = 2.0, .n_p_offset = 0.3};
    for (double d : {0.7, 4.0, 35.0}) {
      EXPECT_NEAR(m.slope(d, pl, cal), (m.expected(d + h, pl, cal) - m.expected(d - h, pl, cal)) / (2 * h), 1e-6);
      const auto g = m.calibration_gradient(d, pl);
      SensorCalibration up = cal, down = cal;
      if (m.measures_range()) {
        up.range_scale += h, down.range_scale -= h;
      } else {
        up.a_offset_db += h, down.a_offset_db -= h;
      }
      EXPECT_NEAR(g[0], (m.expected(d, pl, up) - m.expected(d, pl, down)) / (2 * h), 1e-6);
      up = cal, down = cal;
      if (m.measures_range()) {
        up.range_bias_m += h, down.range_bias_m -= h;
      } else {
        up.n_p_offset += h, down.n_p_offset -= h;
      }
      EXPECT_NEAR(g[1], (m.expected(d, pl, up) - m.expected(d, pl, down)) / (2 * h), 1e-6);
    }
  }
}

}  // namespace
}  // namespace smartobj::core::ranging
