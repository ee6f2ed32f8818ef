#pragma once
// What a received packet measures, and how well: the range sensor model the filter is built around.
//  - rssi (the paper): the CC2420's received power, log-normal in range (Gaussian in dB about eq. (1)), noise
//    sigma_db of the shadowing; PathLossModel holds A, d0 and n_p, the calibration table the range sigma;
//  - gaussian_range (UWB two-way ranging, time of flight, acoustic): a range in metres, z = (1 + scale) d +
//    bias + e, e Gaussian of sigma_m + sigma_per_m d, with an outlier mixture (non-line-of-sight readings,
//    late first paths) of weight outlier_probability, uniform over the environment's span;
//  - table: a range in metres as gaussian_range, its sigma read off the calibration table (distance ->
//    sigma) instead of sigma_m + sigma_per_m d: a sensor someone has measured but not modelled.
// Why one model and not a calibration table for every sensor: a range sensor's error is additive in metres,
// and turning its ranges into dBm by eq. (1) and back makes it log-normal, which it is not.
//
// The device constants a deployment never knows exactly (the range scale and bias, A and n_p) are the
// model's nominal values here; the filter may estimate them (core/slam/sensor_calibration.hpp).
#include <array>
#include <utility>

#include "core/common/config_fields.hpp"
#include "core/ranging/calibration_table.hpp"
#include "core/ranging/path_loss.hpp"

namespace smartobj::core::ranging {

enum class RangeSensorKind { kRssi, kGaussianRange, kTable };
const char* to_string(RangeSensorKind k);

}  // namespace smartobj::core::ranging

template <>
struct smartobj::core::config::EnumNames<smartobj::core::ranging::RangeSensorKind> {
  static constexpr std::array values{std::pair{ranging::RangeSensorKind::kRssi, "rssi"},
                                     std::pair{ranging::RangeSensorKind::kGaussianRange, "gaussian_range"},
                                     std::pair{ranging::RangeSensorKind::kTable, "table"}};
};

namespace smartobj::core::ranging {

// The calibration of one sensor: the nominal constants plus what the filter has estimated of their error.
// All zero: the nominal model.
struct SensorCalibration {
  double range_scale = 0.0;  // range kinds: z = (1 + range_scale) d + range_bias_m
  double range_bias_m = 0.0;
  double a_offset_db = 0.0;  // rssi: A + a_offset_db
  double n_p_offset = 0.0;   // rssi: n_p + n_p_offset
};

struct RangeSensorModel {
  RangeSensorKind kind = RangeSensorKind::kRssi;
  double sigma_m = 0.1;              // gaussian_range: the range sigma at zero distance
  double sigma_per_m = 0.0;          // gaussian_range: its growth per metre of distance
  double outlier_probability = 0.05; // range kinds: the outlier mixture's weight
  double scale = 0.0;                // range kinds: nominal scale error, z = (1 + scale) d + bias_m
  double bias_m = 0.0;               // range kinds: nominal bias

  static constexpr const char* kDefinedIn = "core/ranging/range_sensor_model.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.kind, {"kind", "", {}, "what a packet measures: rssi (dBm, log-normal; the paper), gaussian_range (metres, additive Gaussian with outliers: UWB, time of flight) or table (metres, sigma from the calibration table)"});
    v.field(c.sigma_m, {"sigma_m", "m", Range::between(0.001, 100), "gaussian_range: range sigma at zero distance"});
    v.field(c.sigma_per_m, {"sigma_per_m", "", Range::between(0, 1), "gaussian_range: range sigma's growth per metre of distance"});
    v.field(c.outlier_probability, {"outlier_probability", "", Range::between(0, 0.5), "range kinds: share of readings that are outliers, uniform over the environment"});
    v.field(c.scale, {"scale", "", Range::between(-0.5, 0.5), "range kinds: nominal scale error of the ranges, z = (1 + scale) d + bias_m"});
    v.field(c.bias_m, {"bias_m", "m", Range::between(-100, 100), "range kinds: nominal bias of the ranges"});
  }

  bool measures_range() const { return kind != RangeSensorKind::kRssi; }
  // Range kinds: the range sigma at true distance d (table: the table's row; gaussian_range: sigma_m +
  // sigma_per_m d). As a table (two rows, linear between them and held beyond), for the code that takes one.
  double range_sigma(double distance_m, const CalibrationTable& table) const;
  CalibrationTable gaussian_table() const;

  // The expected reading at true distance d (> 0) under `cal`: dBm for rssi, metres for the range kinds.
  double expected(double distance_m, const PathLossModel& path_loss, const SensorCalibration& cal) const;
  // d expected / d d.
  double slope(double distance_m, const PathLossModel& path_loss, const SensorCalibration& cal) const;
  // d expected / d (the two calibration quantities of this kind): (range_scale, range_bias_m) for the range
  // kinds, (a_offset_db, n_p_offset) for rssi.
  std::array<double, 2> calibration_gradient(double distance_m, const PathLossModel& path_loss) const;
  // d calibration_gradient / d d: the mixed second derivatives of the reading in the distance and the
  // calibration, for a second-order update (a scale error reads more of a longer distance).
  std::array<double, 2> calibration_gradient_slope(double distance_m) const;

  // The log-likelihood of reading z at true distance d: rssi, Gaussian in dB of sigma_db; the range kinds,
  // (1 - eps) N(z; expected, sigma(d)^2) + eps / span_m, span_m the range an outlier is spread over.
  double log_likelihood(double z, double distance_m, const PathLossModel& path_loss, const SensorCalibration& cal,
                        double sigma_db, const CalibrationTable& table, double span_m) const;
};

}  // namespace smartobj::core::ranging
