#pragma once
// Log-distance path-loss model of PAPER.md eq. (1): P(d) = A - 10 n_p log10(d / d0), and its inverse
// d(P) = d0 * 10^((A - P) / (10 n_p)). Also the CC2420 register-to-dBm conversion.
//
// Why a value type with public fields: the model is four numbers that scenarios, the filter and the
// benchmarks all configure; a default-constructed model carries the paper's calibration.
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/common/config_fields.hpp"

namespace smartobj::core::ranging {

// CC2420 datasheet: P[dBm] = RSSI_VAL + RSSI_OFFSET, offset "approximately -45".
inline constexpr double kCc2420RssiOffsetDbm = -45.0;

struct PathLossModel {
  double a_dbm = -45.0;          // A: nominal received power at d0
  double d0_m = 1.071467;        // far-field reference distance
  double n_p = 2.0;              // path-loss exponent
  double rssi_offset_dbm = kCc2420RssiOffsetDbm;

  static constexpr const char* kDefinedIn = "core/ranging/path_loss.hpp";
  // rssi_offset_dbm is not listed: it is the radio's (radio.phy.rssi_offset_dbm, or the log's meta row).
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.a_dbm, {"a_dbm", "dBm", Range::between(-120, 30), "A of eq. (1): the received power the robot expects at d0"});
    v.field(c.d0_m, {"d0_m", "m", Range::between(0.01, 100), "d0 of eq. (1): the reference distance"});
    v.field(c.n_p, {"n_p", "", Range::between(0.5, 10), "n_p of eq. (1): the path-loss exponent"});
  }

  // Register value (signed, 1 dB steps) -> received power.
  double dbm_from_register(std::int8_t rssi_register) const {
    return static_cast<double>(rssi_register) + rssi_offset_dbm;
  }
  // Eq. (1). Defined for every finite power; a power above A gives a range below d0.
  double range_from_dbm(double p_dbm) const;
  double range_from_register(std::int8_t rssi_register) const {
    return range_from_dbm(dbm_from_register(rssi_register));
  }
  // The model's expected power at distance d (d > 0), i.e. h of the dB-domain update. Inline: the particle
  // filters evaluate it for every particle and grid cell of every packet.
  double expected_dbm(double distance_m) const {
    assert(distance_m > 0.0);
    return a_dbm - 10.0 * n_p * std::log10(distance_m / d0_m);
  }
  // d h / d d at distance d: -10 n_p / (d ln 10). Used by the dB-domain Jacobian and the PF's inflation.
  double dbm_slope_per_m(double distance_m) const {
    assert(distance_m > 0.0);
    return -10.0 * n_p / (distance_m * std::numbers::ln10);
  }
};

}  // namespace smartobj::core::ranging
