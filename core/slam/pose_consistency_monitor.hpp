#pragma once
// Watches the innovations of all the mapped motes together for the sign that the ROBOT pose is wrong: several
// motes biased at the same time (RelocalisationConfig says when). The innovation monitor (innovation_monitor.hpp)
// asks the same question of one mote at a time and answers it by re-initialising that mote; this one is asked
// first, so that a robot carried elsewhere (a kidnapping) or fooled by its wheels (a slippery floor) is found
// again instead of its map being thrown away mote by mote.
//
// Per mote, over the last window_s: m = sum(nu / R) / sum(1 / R), var = 1 / sum(1 / R) + mean(H P H^T) and
// T = m^2 / var, chi^2(1) when the pose and the mote are right (innovation_monitor.hpp derives it). A packet the
// EKF's gate refused enters too: a lost robot's packets are the ones the gate refuses.
#include <cstdint>
#include <deque>
#include <map>

#include "core/common/time.hpp"
#include "core/slam/relocalisation_config.hpp"

namespace smartobj::core::slam {

struct PoseConsistency {
  int judged = 0;            // motes with enough information in their window
  double statistic = 0.0;    // sum of the judged motes' statistics, each capped at mote_cap, but the largest
  double threshold = 0.0;    // the chi^2(judged - 1) quantile at 1 - false_alarm
};

// The standard normal quantile at 1 - p (0 < p <= 0.5).
double normal_upper_quantile(double p);
// The chi^2 quantile of `dof` degrees of freedom at 1 - p (Wilson-Hilferty: within a few per cent for dof >= 2),
// and the same from the normal quantile z = normal_upper_quantile(p).
double chi_square_quantile(int dof, double p);
double chi_square_quantile_at(int dof, double z);

class PoseConsistencyMonitor {
 public:
  explicit PoseConsistencyMonitor(const RelocalisationConfig& config)
      : config_(config), z_(normal_upper_quantile(config.false_alarm)) {}

  // A packet of mapped mote `mote` at `time`: innovation nu = z - h, noise variance r (inflated for correlation),
  // predicted variance hph = H P H^T, nominal_variance its variance were it independent (the window counts
  // packets' worth, nominal_variance / r each, as the innovation monitor does).
  void add(common::Time time, std::uint16_t mote, double innovation, double r, double hph, double nominal_variance);
  // The mote left the map: its innovations say nothing of the pose any more.
  void forget(std::uint16_t mote) { windows_.erase(mote); }
  void clear() { windows_.clear(); }
  PoseConsistency consistency(common::Time now) const;
  bool robot_lost(common::Time now) const;

 private:
  struct Entry {
    double time_s;
    double weight;  // 1 / r
    double innovation;
    double hph;
    double worth;   // nominal_variance / r
  };
  RelocalisationConfig config_;
  double z_;  // normal_upper_quantile(false_alarm)
  std::map<std::uint16_t, std::deque<Entry>> windows_;  // ordered: no hash order can reach a verdict
};

}  // namespace smartobj::core::slam
