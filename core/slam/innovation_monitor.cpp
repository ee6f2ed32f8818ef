#include "core/slam/innovation_monitor.hpp"

namespace smartobj::core::slam {

void InnovationMonitor::add(double innovation, double r, double hph, double nominal_variance) {
  if (!(r > 0.0) || !(nominal_variance > 0.0)) return;
  window_.push({1.0 / r, innovation, hph > 0.0 ? hph : 0.0}, nominal_variance / r);
}

double InnovationMonitor::statistic() const {
  if (window_.worth() < config_.min_packets - 1e-9) return 0.0;  // tolerance: a sum of fifths is not exact
  double w = 0.0, wnu = 0.0, whph = 0.0;
  for (const Entry& e : window_) {
    w += e.weight;
    wnu += e.weight * e.innovation;
    whph += e.weight * e.hph;
  }
  const double mean = wnu / w;
  const double variance = 1.0 / w + whph / w;
  return mean * mean / variance;
}

void InnovationMonitor::clear() { window_.clear(); }

}  // namespace smartobj::core::slam
