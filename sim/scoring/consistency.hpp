#pragma once
// Filter-consistency and error metrics used by the metrics report and the SLAM benchmarks.
//  - NEES e^T P^-1 e: for a consistent filter its mean over runs is the state dimension; the average of
//    N runs times N is chi-square with N * dim degrees of freedom, whence the acceptance band.
//  - Euclidean mote error and RMS helpers.
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.hpp"

namespace smartobj::sim::scoring {

// Generic NEES; +infinity if P is not positive definite.
double nees(const Eigen::VectorXd& error, const Eigen::MatrixXd& cov);
// Pose NEES with the heading error wrapped to (-pi, pi].
double pose_nees(const core::common::Pose2D& estimate, const core::common::Pose2D& truth, const Eigen::Matrix3d& cov);
double position_nees(const Eigen::Vector2d& estimate, const core::common::Point2D& truth, const Eigen::Matrix2d& cov);

double position_error(const Eigen::Vector2d& estimate, const core::common::Point2D& truth);
double mean(const std::vector<double>& v);
// sqrt(mean(v^2)): the RMS of errors given as magnitudes.
double rms(const std::vector<double>& v);

// Two-sided band for the average NEES of `runs` independent runs of a `dim`-dimensional state at
// confidence `p` (Wilson-Hilferty approximation of the chi-square quantiles, accurate to <1 % for
// dof >= 10).
struct NeesBand {
  double lower = 0.0;
  double upper = 0.0;
};
NeesBand average_nees_band(int dim, int runs, double p = 0.99);
double chi_square_quantile(double dof, double probability);

}  // namespace smartobj::sim::scoring
