#pragma once
// Readers for the small shapes that recur in a scenario: points, poses, sizes, lists of points.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/map_reader.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::scenario {

// [x, y], each coordinate in `range`.
Point2D parse_point(const YAML::Node& node, const std::string& what, const std::string& file, Range range = {});
// [[x, y], ...] with at least `min_count` points.
std::vector<Point2D> parse_points(const YAML::Node& node, const std::string& what, const std::string& file,
                                  std::size_t min_count);
// {x, y, theta} or {x, y, theta_deg}; theta defaults to 0.
Pose2D parse_pose(const YAML::Node& node, const std::string& what, const std::string& file);
// Reads an angle given as `key` (radians) or `key_deg` (degrees), not both.
double read_angle(MapReader& map, const std::string& key, double fallback);

}  // namespace smartobj::sim::scenario
