#include "sim/radio/radio_config.hpp"

#include "sim/radio/phy.hpp"

namespace smartobj::sim::radio {

std::vector<std::string> validate(const RadioConfig& c) {
  std::vector<std::string> e;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) e.push_back(what);
  };
  need(c.channel.reference_distance_m > 0, "channel.reference_distance_m must be > 0");
  need(c.channel.path_loss_exponent > 0, "channel.path_loss_exponent must be > 0");
  need(c.channel.min_distance_m > 0, "channel.min_distance_m must be > 0");
  need(c.channel.shadowing_sigma_db >= 0, "channel.shadowing_sigma_db must be >= 0");
  need(c.channel.decorrelation_distance_m > 0, "channel.decorrelation_distance_m must be > 0");
  need(c.phy.sensitivity_dbm >= c.phy.noise_floor_dbm - 20, "phy.sensitivity_dbm is implausibly below the noise floor");
  need(cc2420_tx_current_ma(c.phy.tx_power_dbm).has_value(),
       "phy.tx_power_dbm must be a CC2420 level: 0, -1, -3, -5, -7, -10, -15 or -25");
  need(c.phy.rssi_register_min < c.phy.rssi_register_max && c.phy.rssi_register_min >= -128 &&
           c.phy.rssi_register_max <= 127,
       "phy.rssi_register_min/max must satisfy -128 <= min < max <= 127");
  need(c.phy.payload_bytes >= 1 && c.phy.payload_bytes <= max_payload_bytes(),
       "phy.payload_bytes must be 1..114 (11 header + payload + 2 FCS <= 127-byte PSDU)");
  need(c.mac.min_be >= 0 && c.mac.min_be <= c.mac.max_be && c.mac.max_be <= 8,
       "mac.min_be/max_be must satisfy 0 <= min_be <= max_be <= 8");
  need(c.mac.max_csma_backoffs >= 0 && c.mac.max_csma_backoffs <= 5, "mac.max_csma_backoffs must be 0..5");
  need(c.mac.tx_queue_capacity >= 1, "mac.tx_queue_capacity must be >= 1");
  need(c.energy.supply_v > 0 && c.energy.rx_ma >= 0 && c.energy.idle_ma >= 0 && c.energy.sleep_ma >= 0,
       "energy: supply_v must be > 0 and currents >= 0");
  need(c.channel.device_gain_sigma_db >= 0, "channel.device_gain_sigma_db must be >= 0");
  // radio.ranging's keys are checked by their ranges (RangingConfig::fields), where they are read.
  return e;
}

}  // namespace smartobj::sim::radio
