#pragma once
// Self-calibration of the range sensor: the two device constants of its kind (ranging::RangeSensorModel)
// that a deployment never knows exactly join the EKF's robot block as states, with a prior about the
// nominal values: for the range kinds the scale and bias of the ranges, z = (1 + s) d + b; for rssi, in
// the dB domain, the offset of A and of n_p in eq. (1). One value for all motes (the robot's radio's, and
// the share the motes' parts have in common).
//
// Why they are observable: the odometry gives the robot's path in metres, so a range that over-reads by
// 5 % is inconsistent with how the distance to a fixed mote changes as the robot drives; a bias shows
// against the scale where the robot is near and far from the same mote. Why a state rather than a
// correction found offline: a ranging radio's scale error (clock and antenna delay) and a CC2420's
// transmit power and antenna gain differ by part and by mounting, and a map whose ranges over-read by 7 %
// is 7 % too large at best (and at 20-80 m, metres off).
//
// A prior sigma of 0 leaves that state out of the filter (the nominal value is then taken as exact). The
// range states' defaults estimate a ranging radio's calibration with priors wider than any part's; the
// rssi states are off by default (the paper's filter).
#include "core/common/config_fields.hpp"

namespace smartobj::core::slam {

struct SensorCalibrationPrior {
  double range_scale_sigma = 0.1;   // range kinds: s
  double range_bias_sigma_m = 0.5;  // range kinds: b
  double a_dbm_sigma = 0.0;         // rssi, dB domain: A's offset
  double n_p_sigma = 0.0;           // rssi, dB domain: n_p's offset

  static constexpr const char* kDefinedIn = "core/slam/sensor_calibration.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.range_scale_sigma, {"range_scale_sigma", "", Range::between(0, 0.5), "range sensors: prior sigma of the ranges' scale error, estimated by the filter; 0: the nominal sensor.scale is exact"});
    v.field(c.range_bias_sigma_m, {"range_bias_sigma_m", "m", Range::between(0, 100), "range sensors: prior sigma of the ranges' bias, estimated by the filter; 0: the nominal sensor.bias_m is exact"});
    v.field(c.a_dbm_sigma, {"a_dbm_sigma", "dB", Range::between(0, 30), "rssi, db domain: prior sigma of A's error (transmit power, antenna gains), estimated by the filter; 0: path_loss.a_dbm is exact"});
    v.field(c.n_p_sigma, {"n_p_sigma", "", Range::between(0, 5), "rssi, db domain: prior sigma of n_p's error, estimated by the filter; 0: path_loss.n_p is exact"});
  }
};

// The calibration states' estimate, in the sensor kind's two quantities (RangeSensorModel::
// calibration_gradient's order); a sigma of 0: not estimated (the mean stays 0).
struct SensorCalibrationEstimate {
  double first = 0.0, second = 0.0;              // (s, b) or (A offset, n_p offset)
  double first_sigma = 0.0, second_sigma = 0.0;
};

}  // namespace smartobj::core::slam
