#pragma once
// Descriptive statistics for Monte Carlo summaries: mean, sample standard deviation, median and the
// 95 % confidence interval of the mean (mean_interval.hpp). The t quantile is computed here (no Boost): the
// regularised incomplete beta function by its continued fraction, inverted by bisection.
#include <cstddef>
#include <vector>

#include "sim/batch/mean_interval.hpp"

namespace smartobj::sim::batch {

double mean(const std::vector<double>& x);                // NaN when empty
double sample_sd(const std::vector<double>& x);           // n-1 denominator; NaN when n < 2
double median(std::vector<double> x);                     // mean of the two middle values when n is even

// Regularised incomplete beta I_x(a, b), 0 <= x <= 1, a, b > 0.
double incomplete_beta(double a, double b, double x);
// CDF of Student's t with `dof` degrees of freedom (dof > 0, may be fractional).
double student_t_cdf(double t, double dof);
// Quantile: the t with student_t_cdf(t, dof) = p, 0 < p < 1.
double student_t_quantile(double p, double dof);

struct Stats {
  std::size_t n = 0;
  double mean = 0, sd = 0, median = 0;
  double ci_low = 0, ci_high = 0;  // 95 % interval of the mean (mean_interval.hpp); NaN when n < 2
  IntervalKind ci_kind = IntervalKind::none;
};
Stats describe(const std::vector<double>& x, Support support = Support::sample);

}  // namespace smartobj::sim::batch
