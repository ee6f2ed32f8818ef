#include "core/slam/pose_consistency_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace smartobj::core::slam {

double normal_upper_quantile(double p) {
  // Bisection on the tail probability: exact to the double, and the monitor computes it once.
  double lo = 0.0, hi = 40.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double chi_square_quantile(int dof, double p) { return chi_square_quantile_at(dof, normal_upper_quantile(p)); }

double chi_square_quantile_at(int dof, double z) {
  const double k = static_cast<double>(dof);
  const double a = 2.0 / (9.0 * k);
  const double c = 1.0 - a + z * std::sqrt(a);
  return k * c * c * c;
}

void PoseConsistencyMonitor::add(common::Time time, std::uint16_t mote, double innovation, double r, double hph,
                                 double nominal_variance) {
  if (!(r > 0.0) || !(nominal_variance > 0.0) || !std::isfinite(innovation)) return;
  const double t = time.seconds();
  std::deque<Entry>& w = windows_[mote];
  w.push_back({t, 1.0 / r, innovation, hph > 0.0 ? hph : 0.0, nominal_variance / r});
  // Every window is pruned here, so a mote no longer heard stops counting once its packets are old.
  for (auto it = windows_.begin(); it != windows_.end();) {
    std::deque<Entry>& q = it->second;
    while (!q.empty() && q.front().time_s < t - config_.window_s) q.pop_front();
    it = q.empty() ? windows_.erase(it) : std::next(it);
  }
}

PoseConsistency PoseConsistencyMonitor::consistency(common::Time now) const {
  PoseConsistency c;
  const double from = now.seconds() - config_.window_s;
  double worst = 0.0;
  for (const auto& [id, q] : windows_) {
    double w = 0.0, wnu = 0.0, whph = 0.0, worth = 0.0;
    // Newest first, up to window_packets' worth: a window reaching back to before the pose went wrong would
    // dilute the evidence with the packets that still agreed.
    for (auto it = q.rbegin(); it != q.rend() && worth < config_.window_packets; ++it) {
      const Entry& e = *it;
      if (e.time_s < from) break;
      w += e.weight;
      wnu += e.weight * e.innovation;
      whph += e.weight * e.hph;
      worth += e.worth;
    }
    if (worth < config_.min_mote_packets - 1e-9 || !(w > 0.0)) continue;
    const double mean = wnu / w;
    const double t = mean * mean / (1.0 / w + whph / w);
    ++c.judged;
    c.statistic += std::min(t, config_.mote_cap);
    worst = std::max(worst, std::min(t, config_.mote_cap));
  }
  // The worst mote left out: it may be one on the wrong mode, which is no evidence against the pose.
  c.statistic -= worst;
  c.threshold = c.judged > 1 ? chi_square_quantile_at(c.judged - 1, z_) : 0.0;
  return c;
}

bool PoseConsistencyMonitor::robot_lost(common::Time now) const {
  if (!config_.enabled) return false;
  const PoseConsistency c = consistency(now);
  return c.judged >= config_.min_motes && c.statistic > c.threshold;
}

}  // namespace smartobj::core::slam
