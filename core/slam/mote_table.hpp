#pragma once
// The mote map as a table (motes.csv of a run and of a replay):
// `id,initialised,init_time_s,x_m,y_m,cov_xx,cov_xy,cov_yy,observations,rejected,reinitialisations`, one row per
// mote heard, numbers in their shortest exact form (so equal estimates give equal bytes).
#include <string>
#include <vector>

#include "core/slam/range_only_slam.hpp"

namespace smartobj::core::slam {

std::string motes_csv(const std::vector<MoteEstimate>& motes);

}  // namespace smartobj::core::slam
