#include "sim/radio/channel.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace smartobj::sim::radio {

Channel::Channel(const ChannelConfig& config, const WallMap& walls, std::uint64_t master_seed)
    : config_(config), walls_(walls), master_seed_(master_seed) {
  const double k = config_.fading_rayleigh ? 0.0 : std::pow(10.0, config_.fading_k_db / 10.0);
  fading_los_amplitude_ = std::sqrt(k / (k + 1.0));
  fading_scatter_sigma_ = std::sqrt(1.0 / (2.0 * (k + 1.0)));
}

double Channel::path_loss_power_dbm(double tx_power_dbm, double distance_m) const {
  const double d = std::max(distance_m, config_.min_distance_m);
  return config_.reference_power_dbm + tx_power_dbm -
         10.0 * config_.path_loss_exponent * std::log10(d / config_.reference_distance_m);
}

double Channel::shadowing_db(std::uint16_t a, Point2D pa, std::uint16_t b, Point2D pb) {
  if (config_.shadowing_sigma_db <= 0.0) return 0.0;
  const std::uint16_t lo = std::min(a, b), hi = std::max(a, b);
  const Point2D p_lo = a == lo ? pa : pb, p_hi = a == lo ? pb : pa;
  const std::uint32_t key = (static_cast<std::uint32_t>(lo) << 16) | hi;
  auto it = links_.find(key);
  if (it == links_.end()) {
    Link link{p_lo, p_hi, 0.0,
              core::common::Rng::stream(master_seed_, "radio.shadowing." + std::to_string(lo) + "." + std::to_string(hi))};
    link.value_db = config_.shadowing_sigma_db * link.rng.normal();
    return links_.emplace(key, std::move(link)).first->second.value_db;
  }
  Link& link = it->second;
  const double moved = core::common::distance(link.p_lo, p_lo) + core::common::distance(link.p_hi, p_hi);
  if (moved > 0.0) {
    const double rho = std::exp(-moved / config_.decorrelation_distance_m);
    link.value_db = rho * link.value_db + std::sqrt(1.0 - rho * rho) * config_.shadowing_sigma_db * link.rng.normal();
    link.p_lo = p_lo;
    link.p_hi = p_hi;
  }
  return link.value_db;
}

double Channel::fading_db(core::common::Rng& rng) const {
  if (!config_.fading_enabled) return 0.0;
  const double i = fading_los_amplitude_ + fading_scatter_sigma_ * rng.normal();
  const double q = fading_scatter_sigma_ * rng.normal();
  // Floor at -60 dB: a deep fade is a loss anyway and log10(0) is not a power.
  return 10.0 * std::log10(std::max(i * i + q * q, 1e-6));
}

double Channel::received_power_dbm(double tx_power_dbm, std::uint16_t a, Point2D pa, std::uint16_t b, Point2D pb,
                                   core::common::Rng& fading_rng) {
  ++evaluations_;
  return path_loss_power_dbm(tx_power_dbm, core::common::distance(pa, pb)) - wall_loss_db(pa, pb) +
         shadowing_db(a, pa, b, pb) + fading_db(fading_rng);
}

}  // namespace smartobj::sim::radio
