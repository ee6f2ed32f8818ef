#include "sim/scenario/parse_helpers.hpp"

#include "core/common/pose2d.hpp"

namespace smartobj::sim::scenario {

Point2D parse_point(const YAML::Node& node, const std::string& what, const std::string& file, Range range) {
  if (!node.IsSequence() || node.size() != 2)
    fail_at(node, file, what + ": expected a point [x, y], got " + describe_node(node));
  return {to_number(node[0], what + "[0]", file, range), to_number(node[1], what + "[1]", file, range)};
}

std::vector<Point2D> parse_points(const YAML::Node& node, const std::string& what, const std::string& file,
                                  std::size_t min_count) {
  expect_sequence(node, what, file);
  if (node.size() < min_count)
    fail_at(node, file, what + ": expected at least " + std::to_string(min_count) + " points, got " +
                            std::to_string(node.size()));
  std::vector<Point2D> points;
  for (std::size_t i = 0; i < node.size(); ++i)
    points.push_back(parse_point(node[i], what + "[" + std::to_string(i) + "]", file));
  return points;
}

double read_angle(MapReader& map, const std::string& key, double fallback) {
  const bool rad = map.has(key), deg = map.has(key + "_deg");
  if (rad && deg)
    throw ScenarioError(map.location_of(key + "_deg"),
                        map.path_of(key) + ": give either '" + key + "' (radians) or '" + key + "_deg', not both");
  const double r = map.number(key, fallback);
  const double d = map.number(key + "_deg", core::common::rad_to_deg(fallback));
  return deg ? core::common::deg_to_rad(d) : r;
}

Pose2D parse_pose(const YAML::Node& node, const std::string& what, const std::string& file) {
  MapReader map(node, what, file);
  Pose2D pose;
  pose.x = map.required_number("x");
  pose.y = map.required_number("y");
  pose.theta = core::common::wrap_angle(read_angle(map, "theta", 0.0));
  map.finish();
  return pose;
}

}  // namespace smartobj::sim::scenario
