#include "sim/output/trajectory.hpp"

#include <cmath>
#include <cstdio>

namespace smartobj::sim::output {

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

}  // namespace smartobj::sim::output
