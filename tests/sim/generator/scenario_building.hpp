#pragma once
// A loaded Scenario back as the generator's plain geometry, so the checks run on what the loader read (the
// file's numbers), not on the generator's own bookkeeping.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/generator/building.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::generator::testing {

inline Rect footprint(const core::common::Pose2D& pose, double sx, double sy) {
  // The generator turns nothing; a quarter turn would swap the sizes, anything else is not axis-aligned.
  const bool turned = std::abs(std::abs(pose.theta) - std::numbers::pi / 2) < 1e-9;
  EXPECT_TRUE(turned || std::abs(pose.theta) < 1e-9) << "theta " << pose.theta;
  if (turned) std::swap(sx, sy);
  return {pose.x - sx / 2, pose.y - sy / 2, pose.x + sx / 2, pose.y + sy / 2};
}

inline Building building_of(const scenario::Scenario& s) {
  Building b;
  b.bounds = {s.bounds.min.x, s.bounds.min.y, s.bounds.max.x, s.bounds.max.y};
  for (const auto& w : s.walls) {
    const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t k = 0; k < n; ++k)
      b.walls.push_back({w.points[k], w.points[(k + 1) % w.points.size()], w.thickness_m, w.material});
  }
  for (const auto& f : s.furniture) b.furniture.push_back({f.name, footprint(f.pose, f.size_x_m, f.size_y_m), f.height_m, f.texture});
  for (const auto& o : s.objects) {
    Item item;
    item.name = o.name;
    item.mote_id = o.mote_id ? *o.mote_id : 0;
    item.cylinder = o.shape == scenario::Shape::kCylinder;
    const double sy = item.cylinder ? o.size_x_m : o.size_y_m;
    item.footprint = footprint(o.pose, o.size_x_m, sy);
    item.base_z_m = o.base_z_m;
    item.height_m = o.height_m;
    item.texture = o.texture;
    b.objects.push_back(item);
  }
  b.start = {s.robot.start.x, s.robot.start.y};
  b.start_theta = s.robot.start.theta;
  return b;
}

}  // namespace smartobj::sim::generator::testing
