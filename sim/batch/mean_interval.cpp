#include "sim/batch/mean_interval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/batch/stats.hpp"

namespace smartobj::sim::batch {

MeanInterval mean_interval(const std::vector<double>& x, Support support) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (x.size() < 2) return {kNaN, kNaN, IntervalKind::none};
  const double n = static_cast<double>(x.size());
  const double half = student_t_quantile(0.975, n - 1.0) * sample_sd(x) / std::sqrt(n);
  const double m = mean(x);
  const bool non_negative =
      support == Support::sample && std::none_of(x.begin(), x.end(), [](double v) { return v < 0; });
  if (!non_negative) return {m - half, m + half, IntervalKind::student_t};
  return {std::max(m - half, 0.0), m + half, IntervalKind::student_t_cut_at_zero};
}

std::string interval_name(IntervalKind kind) {
  switch (kind) {
    case IntervalKind::none: return "";
    case IntervalKind::student_t: return "t";
    case IntervalKind::student_t_cut_at_zero: return "t_cut_at_0";
  }
  return "";
}

}  // namespace smartobj::sim::batch
