#pragma once
// The propagation model: eq. (1) log-distance mean power, wall penetration losses, per-link log-normal
// shadowing correlated along the motion of the link's ends, and per-packet Rician/Rayleigh fast fading.
#include <cstdint>
#include <unordered_map>

#include "core/common/pose2d.hpp"
#include "core/common/rng.hpp"
#include "sim/radio/radio_config.hpp"
#include "sim/radio/wall_map.hpp"

namespace smartobj::sim::radio {

class Channel {
 public:
  // `walls` must outlive the channel.
  Channel(const ChannelConfig& config, const WallMap& walls, std::uint64_t master_seed);

  // Eq. (1) mean power, without shadowing, fading or walls: A + tx - 10 n_p log10(max(d, d_min) / d0).
  double path_loss_power_dbm(double tx_power_dbm, double distance_m) const;
  double wall_loss_db(Point2D a, Point2D b) const { return walls_.loss_db(a, b); }

  // Shadowing of the link {a, b} (symmetric: reciprocity) at the ends' current positions. A Gauss-Markov
  // process in the distance moved: S' = rho S + sqrt(1 - rho^2) sigma N(0,1), rho = exp(-moved / d_corr),
  // which is exactly Gudmundson's exponential correlation at any sampling. Static links never redraw, so
  // they keep one value for the whole run. Each link draws from its own named stream.
  double shadowing_db(std::uint16_t a, Point2D pa, std::uint16_t b, Point2D pb);

  // One fast-fading power gain in dB (mean linear gain 1).
  double fading_db(core::common::Rng& rng) const;

  // Everything together, for one packet from a (at pa) to b (at pb).
  double received_power_dbm(double tx_power_dbm, std::uint16_t a, Point2D pa, std::uint16_t b, Point2D pb,
                            core::common::Rng& fading_rng);

  const ChannelConfig& config() const { return config_; }
  std::uint64_t evaluations() const { return evaluations_; }

 private:
  struct Link {
    Point2D p_lo, p_hi;  // positions of the lower / higher address at the last evaluation
    double value_db = 0;
    core::common::Rng rng;
  };
  ChannelConfig config_;
  const WallMap& walls_;
  std::uint64_t master_seed_;
  double fading_los_amplitude_ = 1.0;  // sqrt(K / (K + 1))
  double fading_scatter_sigma_ = 0.0;  // per quadrature: sqrt(1 / (2 (K + 1)))
  std::unordered_map<std::uint32_t, Link> links_;  // lookups only: iteration order never reaches outputs
  std::uint64_t evaluations_ = 0;
};

}  // namespace smartobj::sim::radio
