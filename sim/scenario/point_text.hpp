#pragma once
// A point as scenario messages print it: "(2.5, 4)", each number in its shortest exact form, so a point just
// outside a limit ("(10.00001, 1)") does not print as the limit itself.
#include <string>

#include "core/common/config_text.hpp"
#include "core/common/pose2d.hpp"

namespace smartobj::sim::scenario {

inline std::string point_text(double x, double y) {
  return "(" + core::config::exact_number(x) + ", " + core::config::exact_number(y) + ")";
}
inline std::string point_text(const core::common::Point2D& p) { return point_text(p.x, p.y); }

}  // namespace smartobj::sim::scenario
