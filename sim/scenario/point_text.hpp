#pragma once
// A point as scenario messages print it: "(2.5, 4)".
#include <cstdio>
#include <string>

#include "core/common/pose2d.hpp"

namespace smartobj::sim::scenario {

inline std::string point_text(double x, double y) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%g, %g)", x, y);
  return buf;
}
inline std::string point_text(const core::common::Point2D& p) { return point_text(p.x, p.y); }

}  // namespace smartobj::sim::scenario
