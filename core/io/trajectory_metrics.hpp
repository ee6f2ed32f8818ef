#pragma once
// How far an estimated trajectory is from the true one, by the two standard measures as evo defines them
// (Grupp 2017; Sturm et al. 2012):
//  - ATE (absolute trajectory error, evo_ape without alignment): the translation and heading error of each
//    estimated pose against the true pose at its time. No alignment, because the map frame is the start
//    pose's frame: an offset or rotation of the whole estimate is an error of the estimator, not of a frame.
//  - RPE (relative pose error, evo_rpe with --delta 1 --delta_unit m): for consecutive pairs of poses one
//    metre of true travel apart, the error of the estimated motion between them, E = (Ti^-1 Tj)^-1 (Pi^-1 Pj).
//    Drift per metre, blind to where the estimate started.
// Truth is interpolated at the estimate's times; estimates outside the truth's time span are left out.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/io/trajectory.hpp"

namespace smartobj::core::io {

struct ErrorStatistics {
  std::size_t count = 0;
  double rmse = 0.0, mean = 0.0, median = 0.0, max = 0.0;
};

struct TrajectoryErrors {
  ErrorStatistics ate_translation_m;
  ErrorStatistics ate_heading_rad;
  double rpe_delta_m = 1.0;            // the true travel between the poses of an RPE pair
  ErrorStatistics rpe_translation_m;   // per pair
  ErrorStatistics rpe_heading_rad;     // per pair
};

// Statistics of a set of non-negative errors; count 0 when there are none.
ErrorStatistics error_statistics(std::vector<double> errors);

// nullopt when no estimate falls within the truth's time span. rpe_delta_m must be > 0.
std::optional<TrajectoryErrors> trajectory_errors(const Trajectory& estimate, const Trajectory& truth,
                                                  double rpe_delta_m = 1.0);

}  // namespace smartobj::core::io
