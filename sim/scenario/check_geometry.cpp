// Whether the scene can stand as written, judged on the footprints the physics builds (footprint.hpp): no
// object in a wall, in another object or through a piece of furniture, the robot's body clear of everything at
// its start, no waypoint inside a solid. Errors, except an object wholly under a piece of furniture's top: a
// toolbox under a desk is a sensible scene, but the desk is modelled as a solid block (in the physics and for the
// camera), so the object is hidden and out of reach; that is a warning.
#include <cmath>
#include <cstdio>

#include "sim/scenario/bounds_text.hpp"
#include "sim/scenario/footprint.hpp"
#include "sim/scenario/point_text.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

// Objects may touch a wall, furniture or each other (a box against a wall); a centimetre into it is a mistake.
constexpr double kTouchM = 0.01;
constexpr double kHeightSlackM = 1e-9;

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", v);
  return buf;
}

std::string wall_name(std::size_t i) { return "world.walls[" + std::to_string(i) + "]"; }
std::string furniture_name(const Scenario& s, std::size_t i) {
  const std::string n = "world.furniture[" + std::to_string(i) + "]";
  return s.furniture[i].name.empty() ? n : n + " '" + s.furniture[i].name + "'";
}
std::string object_name(const Scenario& s, std::size_t i) {
  return "objects[" + std::to_string(i) + "] '" + s.objects[i].name + "'";
}

void check_objects(const Scenario& s, std::vector<ScenarioWarning>& warnings) {
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const SceneObject& o = s.objects[i];
    const Footprint fo = footprint_of(o);
    const double top = o.base_z_m + o.height_m;
    for (std::size_t w = 0; w < s.walls.size(); ++w)
      for (const Footprint& segment : wall_footprints(s.walls[w]))
        if (const double d = overlap_depth(fo, segment); d > kTouchM)
          throw ScenarioError(o.where, object_name(s, i) + ": stands " + metres(d) + " inside " + wall_name(w));
    for (std::size_t f = 0; f < s.furniture.size(); ++f) {
      const Furniture& fu = s.furniture[f];
      const double d = overlap_depth(fo, footprint_of(fu));
      if (d <= kTouchM || o.base_z_m >= fu.height_m - kHeightSlackM) continue;  // beside it, or on or above its top
      if (top > fu.height_m + kHeightSlackM)
        throw ScenarioError(o.where, object_name(s, i) + ": reaches " + metres(d) + " into " + furniture_name(s, f) +
                                         " and through its top (base_z_m " + metres(o.base_z_m) + ", furniture " +
                                         metres(fu.height_m) + " high)");
      warnings.push_back({o.where, object_name(s, i) + ": stands under the top of " + furniture_name(s, f) +
                                       ", which is a solid block: the camera cannot see it nor the robot reach it"});
    }
    for (std::size_t j = 0; j < i; ++j) {
      const SceneObject& other = s.objects[j];
      const bool same_level = o.base_z_m < other.base_z_m + other.height_m - kHeightSlackM &&
                              other.base_z_m < top - kHeightSlackM;  // one on top of the other is no overlap
      if (const double d = overlap_depth(fo, footprint_of(other)); same_level && d > kTouchM)
        throw ScenarioError(o.where, object_name(s, i) + ": overlaps " + object_name(s, j) + " by " + metres(d));
    }
  }
}

// As the physics checks it before the first step (sim/world/world.cpp), so validate refuses what run would.
void check_robot_start(const Scenario& s) {
  check_body_clear(s, s.robot.start, s.robot.where, "robot.start: " + point_text(s.robot.start.x, s.robot.start.y));
}

// A waypoint inside a solid cannot be reached: the robot would push against it until the route gives it up.
void check_waypoints(const Scenario& s) {
  for (std::size_t k = 0; k < s.route.waypoints.size(); ++k) {
    const Point2D& p = s.route.waypoints[k];
    const Footprint point = Footprint::circle(p, 0.0);
    const SourceLocation& where = k < s.route.waypoint_where.size() ? s.route.waypoint_where[k] : s.route.where;
    const std::string at = "route.waypoints[" + std::to_string(k) + "]: " + point_text(p.x, p.y) + " is inside ";
    for (std::size_t w = 0; w < s.walls.size(); ++w)
      for (const Footprint& segment : wall_footprints(s.walls[w]))
        if (overlap_depth(point, segment) > 0.0) throw ScenarioError(where, at + wall_name(w));
    for (std::size_t f = 0; f < s.furniture.size(); ++f)
      if (overlap_depth(point, footprint_of(s.furniture[f])) > 0.0) throw ScenarioError(where, at + furniture_name(s, f));
    for (std::size_t i = 0; i < s.objects.size(); ++i)
      if (s.objects[i].base_z_m < kObstacleMaxBaseZM && overlap_depth(point, footprint_of(s.objects[i])) > 0.0)
        throw ScenarioError(where, at + object_name(s, i));
  }
}

}  // namespace

void check_body_clear(const Scenario& s, const Pose2D& pose, const SourceLocation& where, const std::string& at) {
  Robot placed = s.robot;
  placed.start = pose;
  const Footprint body = robot_footprint(placed);
  for (const Footprint& side : boundary_footprints(s.bounds))
    if (overlap_depth(body, side) > 0.0) throw ScenarioError(where, at + ": the robot's body reaches " + outside_bounds_text(s.bounds));
  for (std::size_t w = 0; w < s.walls.size(); ++w)
    for (const Footprint& segment : wall_footprints(s.walls[w]))
      if (overlap_depth(body, segment) > 0.0) throw ScenarioError(where, at + " overlaps " + wall_name(w));
  for (std::size_t f = 0; f < s.furniture.size(); ++f)
    if (overlap_depth(body, footprint_of(s.furniture[f])) > 0.0)
      throw ScenarioError(where, at + " overlaps " + furniture_name(s, f));
  for (std::size_t i = 0; i < s.objects.size(); ++i)
    if (s.objects[i].base_z_m < kObstacleMaxBaseZM && overlap_depth(body, footprint_of(s.objects[i])) > 0.0)
      throw ScenarioError(where, at + " overlaps " + object_name(s, i));
}

std::vector<ScenarioWarning> check_geometry(const Scenario& s) {
  std::vector<ScenarioWarning> warnings;
  check_robot_start(s);
  check_objects(s, warnings);
  check_waypoints(s);
  return warnings;
}

}  // namespace smartobj::sim::scenario
