#include "core/ranging/range_sensor_model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace smartobj::core::ranging {

const char* to_string(RangeSensorKind k) { return config::enum_name(k); }

namespace {
// Where the gaussian table's second row sits: beyond any ranging radio's reach, so the linear growth holds
// over every distance a filter meets and is held (not extrapolated) past it.
constexpr double kGaussianTableEndM = 10'000.0;

double normal_log_pdf(double e, double var) { return -0.5 * (e * e / var + std::log(2.0 * std::numbers::pi * var)); }
}  // namespace

double RangeSensorModel::range_sigma(double distance_m, const CalibrationTable& table) const {
  assert(measures_range());
  if (kind == RangeSensorKind::kTable) return table.sigma_at(distance_m);
  return sigma_m + sigma_per_m * std::max(distance_m, 0.0);
}

CalibrationTable RangeSensorModel::gaussian_table() const {
  return CalibrationTable({{0.0, sigma_m}, {kGaussianTableEndM, sigma_m + sigma_per_m * kGaussianTableEndM}});
}

double RangeSensorModel::expected(double distance_m, const PathLossModel& path_loss, const SensorCalibration& cal) const {
  assert(distance_m > 0.0);
  if (measures_range()) return (1.0 + scale + cal.range_scale) * distance_m + bias_m + cal.range_bias_m;
  return path_loss.a_dbm + cal.a_offset_db - 10.0 * (path_loss.n_p + cal.n_p_offset) * std::log10(distance_m / path_loss.d0_m);
}

double RangeSensorModel::slope(double distance_m, const PathLossModel& path_loss, const SensorCalibration& cal) const {
  assert(distance_m > 0.0);
  if (measures_range()) return 1.0 + scale + cal.range_scale;
  return -10.0 * (path_loss.n_p + cal.n_p_offset) / (distance_m * std::numbers::ln10);
}

std::array<double, 2> RangeSensorModel::calibration_gradient(double distance_m, const PathLossModel& path_loss) const {
  assert(distance_m > 0.0);
  if (measures_range()) return {distance_m, 1.0};
  return {1.0, -10.0 * std::log10(distance_m / path_loss.d0_m)};
}

std::array<double, 2> RangeSensorModel::calibration_gradient_slope(double distance_m) const {
  assert(distance_m > 0.0);
  if (measures_range()) return {1.0, 0.0};
  return {0.0, -10.0 / (distance_m * std::numbers::ln10)};
}

double RangeSensorModel::log_likelihood(double z, double distance_m, const PathLossModel& path_loss,
                                        const SensorCalibration& cal, double sigma_db, const CalibrationTable& table,
                                        double span_m) const {
  const double e = z - expected(distance_m, path_loss, cal);
  if (!measures_range()) return normal_log_pdf(e, sigma_db * sigma_db);
  assert(span_m > 0.0);
  const double s = range_sigma(distance_m, table);
  const double inlier = (1.0 - outlier_probability) * std::exp(normal_log_pdf(e, s * s));
  return std::log(inlier + outlier_probability / span_m);
}

}  // namespace smartobj::core::ranging
