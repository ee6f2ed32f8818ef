#pragma once
// The mote map as a table (motes.csv of a run and of a replay), one row per mote heard:
// `id,status,init_time_s,x_m,y_m,cov_xx,cov_xy,cov_yy,guess_x_m,guess_y_m,observations,rejected,reinitialisations`.
// status is `mapped` (x, y and the covariance are the EKF's estimate) or `initialising` (not in the map yet: those
// columns are empty, and guess_x_m/guess_y_m hold the initialiser's provisional position, which may be far off).
// Numbers are in their shortest exact form, so equal estimates give equal bytes.
#include <string>
#include <vector>

#include "core/slam/range_only_slam.hpp"

namespace smartobj::core::slam {

std::string motes_csv(const std::vector<MoteEstimate>& motes);

}  // namespace smartobj::core::slam
