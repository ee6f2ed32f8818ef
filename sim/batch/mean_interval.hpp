#pragma once
// The 95 % confidence interval of a mean, kept where the quantity can be. Errors, times and counts cannot
// be negative, yet the Student t interval of two such values reaches far below zero; a sample with no
// negative value is taken as such a quantity and its t interval is cut at 0. The true mean is >= 0 then, so
// the cut drops only impossible values and keeps the t interval's coverage.
// Not used (bench/batch/interval_coverage.py, exponential errors): a percentile bootstrap covers the mean 46 %
// of the time at n = 2; Cox's log-scale interval assumes log-normal errors and misses the mean of large samples.
#include <string>
#include <vector>

namespace smartobj::sim::batch {

// What the quantity can be: `sample` takes it as non-negative when no value is negative, `real` never does
// (a paired difference may be negative whatever the sample holds).
enum class Support { sample, real };

enum class IntervalKind { none, student_t, student_t_cut_at_zero };

struct MeanInterval {
  double low, high;  // NaN when n < 2
  IntervalKind kind;
};

MeanInterval mean_interval(const std::vector<double>& x, Support support = Support::sample);
// Its name in summary.csv: "", "t", "t_cut_at_0".
std::string interval_name(IntervalKind kind);

}  // namespace smartobj::sim::batch
