#pragma once
// std::exp for the filters' weights and likelihoods, which are often far below e^-745: there the double is 0
// either way, but glibc reaches that 0 through its error-reporting underflow path (errno), which took about
// 10 % of a particle-filter update (bench_slam_cost). Same result to the bit for every argument.
#include <cmath>

namespace smartobj::core::slam {

inline double exp_or_zero(double x) { return x < -746.0 ? 0.0 : std::exp(x); }

}  // namespace smartobj::core::slam
