#pragma once
// The shadowing of one mote's link, tracked as a state instead of being treated as noise: the exact
// likelihood of a packet sequence whose shadowing is an AR(1) process along the robot's travel (what the
// channel, and Gudmundson's model, draw) plus independent per-packet noise (fast fading, the register's
// 1 dB rounding).
//
//   z_k = h_k(m) + s_k + v_k,   s_k = rho_k s_{k-1} + sqrt(1 - rho_k^2) sigma_s w_k,   v_k ~ N(0, sigma_v^2)
//
// For a candidate mote position m the residuals e_k = z_k - h_k(m) are then a scalar linear-Gaussian
// system in s, and a scalar Kalman filter gives the exact log-likelihood by the prediction-error
// decomposition: sum_k log N(e_k - rho_k mu_{k-1}; 0, P_k^- + sigma_v^2).
//
// Why: the cheaper alternative, each packet's variance multiplied by (1 + rho) / (1 - rho)
// (RangeOnlySlamConfig::shadowing_decorrelation_m), keeps the right amount of information but throws away
// its shape: it scores a place by how well it explains the absolute levels, when most of what a correlated
// sequence says about geometry is in how the level changes along the route. In the co-simulated office at
// 4 dB (100 seeds, bench/slam/README.md "Tracked shadowing"), of the 26 motes whose estimate ended more
// than 3 m off, the inflated likelihood over all their packets on the true path peaked within 1.5 m of the
// truth for 9, the tracked one for 20; tracked, the filter's mean mote error went from 0.97 to 0.80 m.
//
// The variance P depends only on the rho sequence, not on m, so one ShadowingVariance serves every
// particle (or grid cell) of a mote, each keeping its own mean: a Rao-Blackwellised particle filter.
namespace smartobj::core::slam {

class ShadowingVariance {
 public:
  ShadowingVariance(double shadowing_sigma_db, double independent_sigma_db)
      : prior_var_(shadowing_sigma_db * shadowing_sigma_db),
        noise_var_(independent_sigma_db * independent_sigma_db),
        var_(prior_var_) {}

  // Before a packet: `rho` is its correlation with the previous one (0: independent, a fresh link).
  // Callers scale their means by the same rho.
  void predict(double rho) { var_ = rho * rho * var_ + (1.0 - rho * rho) * prior_var_; }
  // Variance of the residual e - mean (add any other noise, e.g. the robot's position, on top).
  double innovation_variance() const { return var_ + noise_var_; }
  // The mean moves by gain() * (e - mean); call after the packet's means have moved.
  double gain() const { return var_ / (var_ + noise_var_); }
  void update() { var_ *= 1.0 - gain(); }
  void reset() { var_ = prior_var_; }

  double variance() const { return var_; }

 private:
  double prior_var_;
  double noise_var_;
  double var_;
};

}  // namespace smartobj::core::slam
