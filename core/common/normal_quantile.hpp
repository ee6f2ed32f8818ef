#pragma once
// The standard normal quantile (inverse CDF), by Acklam's rational approximation: |error| < 1.2e-9 on
// (0, 1). Used for chi-square bands of consistency tests and for the camera's noise table.
namespace smartobj::core::common {

// p in (0, 1), exclusive.
double normal_quantile(double p);

}  // namespace smartobj::core::common
