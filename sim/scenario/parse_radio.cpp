// The `radio:` section maps key for key onto sim::radio::RadioConfig (sim/radio/radio_config.hpp),
// whose defaults are the paper's constants and the published 802.15.4 / CC2420 figures.
#include "sim/radio/radio_config.hpp"
#include "sim/scenario/field_yaml.hpp"
#include "sim/scenario/section_parsers.hpp"
#include "sim/scenario/sigma_table_file.hpp"

namespace smartobj::sim::scenario {

namespace {

void parse_channel(const YAML::Node& node, const ParseContext& ctx, radio::ChannelConfig& c) {
  MapReader map(node, "radio.channel", ctx.file);
  c.reference_power_dbm = map.number("reference_power_dbm", c.reference_power_dbm, Range{-120.0, 20.0});
  c.reference_distance_m = map.number("reference_distance_m", c.reference_distance_m, Range{0.01, 100.0});
  c.path_loss_exponent = map.number("path_loss_exponent", c.path_loss_exponent, Range{1.0, 8.0});
  c.min_distance_m = map.number("min_distance_m", c.min_distance_m, Range{0.001, 10.0});
  c.shadowing_sigma_db = map.number("shadowing_sigma_db", c.shadowing_sigma_db, Range{0.0, 20.0});
  c.decorrelation_distance_m = map.number("decorrelation_distance_m", c.decorrelation_distance_m, Range{0.01, 1000.0});
  c.fading_enabled = map.boolean("fading_enabled", c.fading_enabled);
  c.fading_rayleigh = map.boolean("fading_rayleigh", c.fading_rayleigh);
  c.fading_k_db = map.number("fading_k_db", c.fading_k_db, Range{-20.0, 40.0});
  c.device_gain_sigma_db = map.number("device_gain_sigma_db", c.device_gain_sigma_db, Range{0.0, 20.0});
  map.finish();
}

void parse_ranging(const YAML::Node& node, const ParseContext& ctx, radio::RangingConfig& r) {
  MapReader map(node, "radio.ranging", ctx.file);
  read_fields(map, r);
  resolve_sigma_table_file(map, "sigma_table_file", ctx.base_dir, r.sigma_table_file);
  map.finish();
}

void parse_phy(const YAML::Node& node, const ParseContext& ctx, radio::PhyConfig& p) {
  MapReader map(node, "radio.phy", ctx.file);
  p.noise_floor_dbm = map.number("noise_floor_dbm", p.noise_floor_dbm, Range{-150.0, -30.0});
  p.sensitivity_dbm = map.number("sensitivity_dbm", p.sensitivity_dbm, Range{-150.0, -30.0});
  p.cca_threshold_dbm = map.number("cca_threshold_dbm", p.cca_threshold_dbm, Range{-150.0, 0.0});
  p.tx_power_dbm = map.number("tx_power_dbm", p.tx_power_dbm, Range{-25.0, 0.0});
  p.rssi_offset_dbm = map.number("rssi_offset_dbm", p.rssi_offset_dbm, Range{-100.0, 0.0});
  p.rssi_register_min = static_cast<int>(map.integer("rssi_register_min", p.rssi_register_min, Range{-128, 127}));
  p.rssi_register_max = static_cast<int>(map.integer("rssi_register_max", p.rssi_register_max, Range{-128, 127}));
  p.payload_bytes = static_cast<std::size_t>(map.integer("payload_bytes", static_cast<std::int64_t>(p.payload_bytes), Range{1, 114}));
  map.finish();
}

void parse_mac(const YAML::Node& node, const ParseContext& ctx, radio::MacConfig& m) {
  MapReader map(node, "radio.mac", ctx.file);
  m.min_be = static_cast<int>(map.integer("min_be", m.min_be, Range{0, 8}));
  m.max_be = static_cast<int>(map.integer("max_be", m.max_be, Range{0, 8}));
  m.max_csma_backoffs = static_cast<int>(map.integer("max_csma_backoffs", m.max_csma_backoffs, Range{0, 5}));
  m.tx_queue_capacity =
      static_cast<std::size_t>(map.integer("tx_queue_capacity", static_cast<std::int64_t>(m.tx_queue_capacity), Range{1, 1024}));
  map.finish();
}

void parse_energy(const YAML::Node& node, const ParseContext& ctx, radio::EnergyConfig& e) {
  MapReader map(node, "radio.energy", ctx.file);
  e.supply_v = map.number("supply_v", e.supply_v, Range{0.5, 10.0});
  e.rx_ma = map.number("rx_ma", e.rx_ma, Range{0.0, 1000.0});
  e.idle_ma = map.number("idle_ma", e.idle_ma, Range{0.0, 1000.0});
  e.sleep_ma = map.number("sleep_ma", e.sleep_ma, Range{0.0, 1000.0});
  map.finish();
}

}  // namespace

void parse_radio(const YAML::Node& node, const ParseContext& ctx, radio::RadioConfig& out) {
  MapReader map(node, "radio", ctx.file);
  if (const YAML::Node n = map.child("channel")) parse_channel(n, ctx, out.channel);
  if (const YAML::Node n = map.child("phy")) parse_phy(n, ctx, out.phy);
  if (const YAML::Node n = map.child("mac")) parse_mac(n, ctx, out.mac);
  if (const YAML::Node n = map.child("energy")) parse_energy(n, ctx, out.energy);
  if (const YAML::Node n = map.child("ranging")) parse_ranging(n, ctx, out.ranging);
  map.finish();
  // Cross-key rules (a CC2420 power level, min_be <= max_be, ...) live with the radio model itself.
  const std::vector<std::string> problems = radio::validate(out);
  if (!problems.empty()) throw ScenarioError(map.location(), "radio." + problems.front());
}

}  // namespace smartobj::sim::scenario
