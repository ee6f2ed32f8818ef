// Maps one mote from noise-free RSSI while the robot drives a circle round it; prints the mote's error and
// fails if the filter did not map it within half a metre.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/slam/range_only_slam.hpp"

int main() {
  using namespace smartobj::core;
  slam::RangeOnlySlamConfig config;
  config.bounds = slam::EnvironmentBounds(-6.0, -6.0, 6.0, 6.0);
  slam::RangeOnlySlam filter(config, common::Rng(7));

  const Eigen::Vector2d mote(2.0, 1.0);
  const double radius = 3.0, step = 0.1;
  double x = 0.0, y = -radius, heading = 0.0;  // starts at the circle's bottom, heading along it
  common::Time t = common::Time::zero();
  for (int i = 0; i < 3 * 189; ++i) {  // three laps
    t = t + common::Time::ms(250);
    const double turn = step / radius;
    filter.predict({t, step, turn});
    x += step * std::cos(heading + turn / 2);
    y += step * std::sin(heading + turn / 2);
    heading += turn;
    const double d = std::hypot(mote.x() - x, mote.y() - y);
    filter.observe({t, 1, config.path_loss.expected_dbm(d)});
  }
  const auto estimate = filter.mote(1);
  if (!estimate || !estimate->initialised) {
    std::printf("mote 1 not mapped\n");
    return 1;
  }
  // The map frame is the robot's start pose: (0, -radius) heading +x in the world above.
  const Eigen::Vector2d in_world(estimate->mean.x(), estimate->mean.y() - radius);
  const double error = (in_world - mote).norm();
  std::printf("mote 1 mapped %.3f m from the truth\n", error);
  return error < 0.5 ? 0 : 1;
}
