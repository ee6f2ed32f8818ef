#pragma once
// Optional short median pre-filter on raw RSSI, per mote: the value passed on is the median of the last
// `window` readings (fewer at the start). A median removes isolated deep fades and interference spikes
// that a mean would smear; it does not remove shadowing. Window 1 disables it.
// Caveat (why it is off by default): consecutive outputs share readings, so they are correlated while the
// EKF assumes white noise; with a window w the filter becomes overconfident by roughly a factor w.
#include <cstdint>
#include <deque>
#include <map>

namespace smartobj::core::slam {

class RssiMedianFilter {
 public:
  explicit RssiMedianFilter(int window) : window_(window < 1 ? 1 : window) {}
  double push(std::uint16_t mote_id, double rssi_dbm);
  int window() const { return window_; }

 private:
  int window_;
  std::map<std::uint16_t, std::deque<double>> history_;
};

}  // namespace smartobj::core::slam
