#include "sim/radio/ranging_radio.hpp"

#include <algorithm>
#include <string>

namespace smartobj::sim::radio {

RangingDeviceError ranging_device_error(const RangingConfig& config, std::uint64_t master_seed, std::uint16_t address) {
  RangingDeviceError e;
  if (config.scale_sigma > 0.0 || config.bias_sigma_m > 0.0) {
    core::common::Rng rng = core::common::Rng::stream(master_seed, "radio.ranging.device." + std::to_string(address));
    e.scale = rng.normal(0.0, config.scale_sigma);
    e.bias_m = rng.normal(0.0, config.bias_sigma_m);
  }
  return e;
}

double device_gain_db(const ChannelConfig& config, std::uint64_t master_seed, std::uint16_t address) {
  if (!(config.device_gain_sigma_db > 0.0)) return 0.0;
  return core::common::Rng::stream(master_seed, "radio.device_gain." + std::to_string(address))
      .normal(0.0, config.device_gain_sigma_db);
}

RangingRadio::RangingRadio(const RangingConfig& config, std::uint64_t master_seed)
    : config_(config), master_seed_(master_seed), rng_(core::common::Rng::stream(master_seed, "radio.ranging")) {
  if (!config_.sigma_table_file.empty())
    sigma_table_ = core::ranging::CalibrationTable::from_csv_file(config_.sigma_table_file);
}

double RangingRadio::noise_sigma_m(double distance_m) const {
  return sigma_table_ ? sigma_table_->sigma_at(distance_m) : config_.sigma_m + config_.sigma_per_m * distance_m;
}

void RangingRadio::add_node(std::uint16_t address) { devices_[address] = ranging_device_error(config_, master_seed_, address); }

double RangingRadio::link_scale(std::uint16_t a, std::uint16_t b) const {
  return config_.scale + 0.5 * (devices_.at(a).scale + devices_.at(b).scale);
}

double RangingRadio::link_bias_m(std::uint16_t a, std::uint16_t b) const {
  return config_.bias_m + 0.5 * (devices_.at(a).bias_m + devices_.at(b).bias_m);
}

double RangingRadio::measure(std::uint16_t a, std::uint16_t b, double distance_m) {
  double z = (1.0 + link_scale(a, b)) * distance_m + link_bias_m(a, b) + rng_.normal(0.0, noise_sigma_m(distance_m));
  // Drawn only when outliers are configured, so the Gaussian part's numbers do not depend on them.
  if (config_.outlier_probability > 0.0 && rng_.uniform() < config_.outlier_probability)
    z += rng_.uniform(0.0, config_.outlier_max_m);
  return std::max(z, config_.min_range_m);
}

}  // namespace smartobj::sim::radio
