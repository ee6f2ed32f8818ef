#pragma once
// The ranging radio of RangingConfig (radio_config.hpp): each node's own scale and bias errors, drawn when it
// joins, and one measured range per received frame. Its own streams, so turning it on changes no other
// model's numbers.
#include <cstdint>
#include <map>
#include <optional>

#include "core/common/rng.hpp"
#include "core/ranging/calibration_table.hpp"
#include "sim/radio/radio_config.hpp"

namespace smartobj::sim::radio {

// A node's own errors, as it draws them when it joins (a pure function of the seed and its address, so that
// scoring can know the truth without the medium).
struct RangingDeviceError {
  double scale = 0.0;
  double bias_m = 0.0;
};
RangingDeviceError ranging_device_error(const RangingConfig& config, std::uint64_t master_seed, std::uint16_t address);
// A node's transmit-power and antenna-gain offset (ChannelConfig::device_gain_sigma_db), likewise.
double device_gain_db(const ChannelConfig& config, std::uint64_t master_seed, std::uint16_t address);

class RangingRadio {
 public:
  RangingRadio(const RangingConfig& config, std::uint64_t master_seed);

  // Draws the node's errors (no draw when the config has no spread).
  void add_node(std::uint16_t address);
  // The link's true scale and bias (the means plus its ends' errors): what a filter's calibration estimates.
  double link_scale(std::uint16_t a, std::uint16_t b) const;
  double link_bias_m(std::uint16_t a, std::uint16_t b) const;
  // One measured range between a and b at true distance d.
  double measure(std::uint16_t a, std::uint16_t b, double distance_m);
  // The noise sigma at true distance d: the table's when the config names one.
  double noise_sigma_m(double distance_m) const;

 private:
  RangingConfig config_;
  std::uint64_t master_seed_;
  core::common::Rng rng_;
  std::map<std::uint16_t, RangingDeviceError> devices_;
  std::optional<core::ranging::CalibrationTable> sigma_table_;
};

}  // namespace smartobj::sim::radio
