#pragma once
// Cramer-Rao bound for RSS localisation under log-normal shadowing (Patwari et al. 2003, PAPER.md):
//   b = (10 n_p / (sigma_dB ln 10))^2,  F = b * sum_i u_i u_i^T / d_i^2,  RMS error >= sqrt(trace(F^-1)),
// with u_i the unit vector from measurement position r_i to the node p and d_i = |p - r_i|.
// It assumes the measurement positions are known exactly; SLAM does not know them, so the bound is a
// floor the filter cannot reach, and the ratio to it says how much the unknown robot path costs.
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.hpp"

namespace smartobj::sim::scoring {

// Fisher information of the node position; positions closer than 1 cm to the node are skipped (F is
// unbounded there and no real antenna pair is that close).
Eigen::Matrix2d rss_fisher_information(const std::vector<core::common::Point2D>& measurement_positions,
                                       const core::common::Point2D& node, double sigma_db, double n_p);
// sqrt(trace(F^-1)); +infinity when F is singular (fewer than two non-collinear directions).
double rss_crlb_rms(const std::vector<core::common::Point2D>& measurement_positions,
                    const core::common::Point2D& node, double sigma_db, double n_p);

// The same bound when the shadowing of successive measurements is correlated as the co-simulator's channel
// makes it (Gudmundson): an AR(1) sequence along the positions in order, rho_i = exp(-|r_i - r_{i-1}| / d).
// Whitening gives F = sum_i g_i g_i^T with g_1 = grad h_1 / sigma and
// g_i = (grad h_i - rho_i grad h_{i-1}) / (sigma sqrt(1 - rho_i^2)); a measurement from the same place as
// the last (rho > 1 - 1e-9) adds nothing. decorrelation_m <= 0 gives rss_fisher_information. Why: Patwari's
// bound counts every packet as independent, so on correlated data it is not a bound the data allow; this one
// is (fast fading on top only lowers the information further).
Eigen::Matrix2d rss_fisher_information_correlated(const std::vector<core::common::Point2D>& measurement_positions,
                                                  const core::common::Point2D& node, double sigma_db, double n_p,
                                                  double decorrelation_m);
double rss_crlb_rms_correlated(const std::vector<core::common::Point2D>& measurement_positions,
                               const core::common::Point2D& node, double sigma_db, double n_p,
                               double decorrelation_m);

}  // namespace smartobj::sim::scoring
