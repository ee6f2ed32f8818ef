#include "core/slam/rssi_median_filter.hpp"

#include <algorithm>
#include <vector>

namespace smartobj::core::slam {

double RssiMedianFilter::push(std::uint16_t mote_id, double rssi_dbm) {
  if (window_ == 1) return rssi_dbm;
  auto& h = history_[mote_id];
  h.push_back(rssi_dbm);
  if (static_cast<int>(h.size()) > window_) h.pop_front();
  std::vector<double> v(h.begin(), h.end());
  const auto mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double upper = v[mid];
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

}  // namespace smartobj::core::slam
