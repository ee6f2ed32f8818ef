#pragma once
// Every parameter of the radio model, with defaults that reproduce the paper (eq. 1) and the published
// IEEE 802.15.4 / CC2420 figures (PAPER.md, "Published radio facts"). The scenario's `radio:` section maps
// onto these structs key for key (the names below are the YAML keys); units are SI or suffixed.
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/config_fields.hpp"
#include "core/common/time.hpp"

namespace smartobj::sim::radio {

using core::common::Time;

struct ChannelConfig {
  // Eq. (1): P(d) = A + (tx_power - 0 dBm) - 10 n_p log10(d / d0) - walls + shadowing + fading.
  double reference_power_dbm = -45.0;  // A: mean received power at d0 for the reference TX power of 0 dBm
  double reference_distance_m = 1.071467;  // d0
  double path_loss_exponent = 2.0;         // n_p
  double min_distance_m = 0.1;  // closer than this is evaluated at this distance (near field, no singularity)
  // Log-normal shadowing, per link, correlated along the motion of either end (Gudmundson 1991):
  // corr(delta) = exp(-delta / decorrelation_distance_m), delta = distance the link's ends moved.
  double shadowing_sigma_db = 4.0;  // indoor 4-8 dB; 0 disables
  double decorrelation_distance_m = 2.0;
  // Per-packet fast fading: Rician power gain with K factor `fading_k_db` (Rayleigh if fading_rayleigh).
  // Mean power gain 1, so fading adds spread, not bias; fading_enabled false leaves mean + shadowing only.
  bool fading_enabled = true;
  bool fading_rayleigh = false;
  double fading_k_db = 10.0;
  // Parts differ: each node's transmit power and antenna gain are off the nominal by its own offset, drawn
  // once per node from N(0, sigma^2) (stream "radio.device_gain.<address>") and added to every packet it
  // sends and receives (an antenna's gain is the same both ways). CC2420 parts and their mountings differ by a
  // few dB. 0: every node nominal.
  double device_gain_sigma_db = 0.0;
};

// A ranging radio beside the CC2420 on every node (UWB two-way ranging, time of flight): each received frame
// also reports the distance measured to its sender, z = (1 + s) d + b + e, floored at min_range_m, with e
// Gaussian of sigma_m + sigma_per_m d (or of the sigma a distance_m,sigma_m table gives at d, a filter's
// calibration table measured on real radios) and, with probability outlier_probability, a non-line-of-sight
// over-read uniform in [0, outlier_max_m] on top. The link's s and b are the means `scale` and `bias_m` plus
// the average of its two ends' own errors, drawn once per node from N(0, scale_sigma^2) and N(0,
// bias_sigma_m^2) (stream "radio.ranging.device.<address>"); e and the outliers come from "radio.ranging".
struct RangingConfig {
  bool enabled = false;
  double sigma_m = 0.1;
  double sigma_per_m = 0.0;
  double outlier_probability = 0.0;
  double outlier_max_m = 10.0;
  double scale = 0.0;
  double scale_sigma = 0.0;
  double bias_m = 0.0;
  double bias_sigma_m = 0.0;
  double min_range_m = 0.01;
  std::string sigma_table_file;  // absolute once parsed; empty: sigma_m + sigma_per_m d

  // The one list of its keys: the scenario's parser and writer, the schema table and set_field read it.
  static constexpr const char* kDefinedIn = "sim/radio/radio_config.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using core::config::Range;
    v.field(c.enabled, {"enabled", "", {}, "every node has a ranging radio too (UWB, time of flight): each received frame reports a range"});
    v.field(c.sigma_m, {"sigma_m", "m", Range::between(0.001, 100), "range noise sigma at zero distance"});
    v.field(c.sigma_per_m, {"sigma_per_m", "", Range::between(0, 1), "range noise sigma's growth per metre of distance"});
    v.field(c.outlier_probability, {"outlier_probability", "", Range::between(0, 1), "share of ranges that over-read (non-line-of-sight)"});
    v.field(c.outlier_max_m, {"outlier_max_m", "m", Range::between(0, 1000), "an outlier over-reads by up to this, uniform"});
    v.field(c.scale, {"scale", "", Range::between(-0.5, 0.5), "mean scale error of the ranges, z = (1 + s) d + b"});
    v.field(c.scale_sigma, {"scale_sigma", "", Range::between(0, 0.5), "spread of each node's own scale error"});
    v.field(c.bias_m, {"bias_m", "m", Range::between(-100, 100), "mean bias of the ranges"});
    v.field(c.bias_sigma_m, {"bias_sigma_m", "m", Range::between(0, 100), "spread of each node's own bias"});
    v.field(c.min_range_m, {"min_range_m", "m", Range::between(0.001, 100), "a range is floored at this"});
    v.field(c.sigma_table_file, {"sigma_table_file", "", {}, "distance_m,sigma_m CSV of the noise sigma by true distance, relative to the scenario (replaces sigma_m and sigma_per_m); absent: sigma_m + sigma_per_m d"});
  }
};

struct PhyConfig {
  double noise_floor_dbm = -100.0;
  double sensitivity_dbm = -95.0;  // a frame weaker than this is never synchronised
  double cca_threshold_dbm = -77.0;
  double tx_power_dbm = 0.0;       // default for every node; must be a CC2420 level (phy.hpp)
  double rssi_offset_dbm = -45.0;  // P = RSSI_VAL + RSSI_OFFSET
  int rssi_register_min = -128;    // the register is an int8; a tighter range models a saturating front end
  int rssi_register_max = 127;
  std::size_t payload_bytes = 28;  // TinyOS TOSH_DATA_LENGTH; header 11 + payload + FCS 2 <= 127 (PSDU)
};

struct MacConfig {
  int min_be = 3;           // macMinBE
  int max_be = 5;           // macMaxBE
  int max_csma_backoffs = 4;  // macMaxCSMABackoffs
  std::size_t tx_queue_capacity = 8;
};

// CC2420 currents at `supply_v` (datasheet); TX current follows the power level (phy.hpp table).
struct EnergyConfig {
  double supply_v = 3.0;
  double rx_ma = 18.8;
  double idle_ma = 0.426;
  double sleep_ma = 0.020;
};

struct RadioConfig {
  ChannelConfig channel;
  PhyConfig phy;
  MacConfig mac;
  EnergyConfig energy;
  RangingConfig ranging;
};

// Human-readable problems with the configuration, empty when valid (the lead's YAML layer reports these
// with file/line; the Medium throws std::invalid_argument on the first).
std::vector<std::string> validate(const RadioConfig& config);

}  // namespace smartobj::sim::radio
