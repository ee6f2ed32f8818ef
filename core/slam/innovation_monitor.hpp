#pragma once
// Watches the innovations of one mote in the EKF for a sustained bias: the sign that the mote joined on
// the wrong mode of its likelihood (a mirror image across the route, the wrong side of a wall) and the
// EKF is now explaining the data by dragging the robot instead of moving the mote.
//
// Why a windowed test and not the per-packet gate: with correlated shadowing each packet's variance is
// inflated (RangeOnlySlamConfig::shadowing_decorrelation_m), so a packet 10 dB louder than predicted has
// an NIS of ~2 and passes the 3-sigma gate; twenty such packets in a row do not. Measured in the
// co-simulated office: the 27 of 800 motes that ended more than 3 m off had no gate rejection at all.
//
// The statistic: over the last `window_packets` packets' worth of information (a packet whose variance is
// inflated by f counts 1/f, as in the particle filter), the information-weighted mean innovation m = sum(nu / R) / sum(1 / R). If the mote's estimate is right,
// m ~ N(0, 1 / sum(1/R) + mean(H P H^T)): the first term is the noise averaged over the window, the
// second the estimate's own uncertainty, which is common to every packet of the window and so does not
// average out. T = m^2 / that variance is chi^2(1); the mote is inconsistent when T > threshold once the
// window holds at least min_information. A rejected packet is evidence too and enters the window.
#include "core/common/config_fields.hpp"
#include "core/slam/information_window.hpp"

namespace smartobj::core::slam {

struct InnovationMonitorConfig {
  bool enabled = true;
  // Measured over 100 seeds of the synthetic hall and of the co-simulated office at 2-8 dB (bench/slam):
  // a 10-packet window or a threshold of 9 re-initialised hundreds of good motes (hall, 4 dB: 236, mean
  // error 0.63 -> 0.93 m); 20 / 10 / 20 re-initialises 9 motes there and takes divergences from 2 to 0.
  double window_packets = 20.0;  // packets' worth of information in the window
  double min_packets = 10.0;     // no verdict on less
  double threshold = 20.0;       // chi^2(1): 4.5 sigma, a per-test false alarm of 8e-6

  static constexpr const char* kDefinedIn = "core/slam/innovation_monitor.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.enabled, {"enabled", "", {}, "a mote whose innovations stay biased, or whose packets favour another place, is initialised again"});
    v.field(c.window_packets, {"window_packets", "", Range::between(1, 1e6), "packets' worth of information in the monitor's window"});
    v.field(c.min_packets, {"min_packets", "", Range::between(1, 1e6), "no verdict on less information than this"});
    v.field(c.threshold, {"threshold", "", Range::between(1, 1e6), "chi-square(1) statistic above which a mote is inconsistent"});
  }
};

class InnovationMonitor {
 public:
  explicit InnovationMonitor(const InnovationMonitorConfig& config) : config_(config), window_(config.window_packets) {}

  // innovation nu = z - h, noise variance r (inflated for correlation), predicted variance hph = H P H^T,
  // nominal_variance: the same packet's variance were it independent of the others (r / nominal_variance
  // is its inflation factor), so that the window counts packets' worth.
  void add(double innovation, double r, double hph, double nominal_variance);
  // The chi^2(1) statistic over the window; 0 while it holds less than min_packets.
  double statistic() const;
  bool inconsistent() const { return config_.enabled && statistic() > config_.threshold; }
  void clear();

 private:
  struct Entry {
    double weight;      // 1 / r
    double innovation;
    double hph;
  };
  InnovationMonitorConfig config_;
  InformationWindow<Entry> window_;  // each packet worth nominal_variance / r
};

}  // namespace smartobj::core::slam
