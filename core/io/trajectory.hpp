#pragma once
// A sampled trajectory and its TUM text form ("timestamp tx ty tz qx qy qz qw", readable by evo).
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"

namespace smartobj::core::io {

struct StampedPose {
  core::common::Time time;
  core::common::Pose2D pose;
};

using Trajectory = std::vector<StampedPose>;

// The pose at t by linear interpolation (heading the short way), or nullopt outside the samples.
std::optional<core::common::Pose2D> pose_at(const Trajectory& trajectory, core::common::Time t);

// Fixed-precision text, so equal trajectories give equal bytes.
std::string to_tum(const Trajectory& trajectory);

}  // namespace smartobj::core::io
