#include "core/io/trajectory.hpp"

#include <algorithm>

#include <cmath>
#include <cstdio>

namespace smartobj::core::io {

std::optional<core::common::Pose2D> pose_at(const Trajectory& trajectory, core::common::Time t) {
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), t,
                                      [](const StampedPose& sample, core::common::Time at) { return sample.time < at; });
  if (after == trajectory.end()) return std::nullopt;
  if (after->time == t) return after->pose;
  if (after == trajectory.begin()) return std::nullopt;
  const StampedPose& a = *(after - 1);
  const StampedPose& b = *after;
  const double f = (t - a.time).seconds() / (b.time - a.time).seconds();
  return core::common::Pose2D{a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
                              a.pose.theta + f * core::common::wrap_angle(b.pose.theta - a.pose.theta)};
}

std::string to_tum(const Trajectory& trajectory) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  char line[160];
  for (const StampedPose& s : trajectory) {
    // A planar pose is a rotation about z: q = (0, 0, sin(theta/2), cos(theta/2)).
    const double half = s.pose.theta / 2;
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f 0.000000 0.000000 0.000000 %.9f %.9f\n", s.time.seconds(),
                  s.pose.x, s.pose.y, std::sin(half), std::cos(half));
    text += line;
  }
  return text;
}

}  // namespace smartobj::core::io
