#include <algorithm>
#include <cmath>
#include <map>

#include "core/common/did_you_mean.hpp"
#include "core/common/quoted_value.hpp"
#include "core/protocol/messages.hpp"
#include "sim/scenario/bounds_text.hpp"
#include "sim/scenario/point_text.hpp"
#include "sim/scenario/section_parsers.hpp"
#include "sim/scenario/size_limits.hpp"

namespace smartobj::sim::scenario {

namespace {

bool inside(const Bounds& b, const Point2D& p) {
  constexpr double kSlack = 1e-9;
  return p.x >= b.min.x - kSlack && p.x <= b.max.x + kSlack && p.y >= b.min.y - kSlack && p.y <= b.max.y + kSlack;
}


}  // namespace

void check_consistency(const Scenario& s, const ParseContext& /*ctx*/) {
  std::vector<std::string> material_names;
  for (const auto& [name, m] : s.materials) material_names.push_back(name);
  for (std::size_t i = 0; i < s.walls.size(); ++i) {
    const Wall& w = s.walls[i];
    const std::string what = "world.walls[" + std::to_string(i) + "]";
    if (!s.materials.count(w.material)) {
      std::string message = what + ".material: unknown material " + core::common::quoted_value(w.material);
      if (const auto m = core::common::closest_match(w.material, material_names)) message += " (did you mean '" + *m + "'?)";
      else message += "; define it under world.materials";
      throw ScenarioError(w.where, message);
    }
    for (const Point2D& p : w.points)
      if (!inside(s.bounds, p)) throw ScenarioError(w.where, what + ": point " + point_text(p) + " is " + outside_bounds_text(s.bounds));
  }
  for (std::size_t i = 0; i < s.furniture.size(); ++i)
    if (!inside(s.bounds, {s.furniture[i].pose.x, s.furniture[i].pose.y}))
      throw ScenarioError(s.furniture[i].where, "world.furniture[" + std::to_string(i) + "]: centre is " + outside_bounds_text(s.bounds));

  std::map<std::string, std::size_t> names;
  std::map<std::uint16_t, std::size_t> motes;
  std::size_t smart = 0;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const SceneObject& o = s.objects[i];
    const std::string what = "objects[" + std::to_string(i) + "]";
    if (!inside(s.bounds, {o.pose.x, o.pose.y}))
      throw ScenarioError(o.where, what + ": position " + point_text({o.pose.x, o.pose.y}) + " is " + outside_bounds_text(s.bounds));
    if (auto [it, fresh] = names.emplace(o.name, i); !fresh)
      throw ScenarioError(o.where, what + ".name: " + core::common::quoted_value(o.name) + " is already used by objects[" +
                                       std::to_string(it->second) + "]");
    if (o.mote_id && ++smart > kMaxMotes)
      throw ScenarioError(o.where, what + ": more than " + std::to_string(kMaxMotes) +
                                       " smart objects (motes); a run of more would not end in useful time (the cost "
                                       "grows faster than the mote count: see sim/scenario/size_limits.hpp)");
    if (o.mote_id) {
      if (auto [it, fresh] = motes.emplace(*o.mote_id, i); !fresh)
        throw ScenarioError(o.where, what + ".mote_id: " + std::to_string(*o.mote_id) + " is already used by objects[" +
                                         std::to_string(it->second) + "]");
    }
  }

  const Robot& r = s.robot;
  const Point2D start{r.start.x, r.start.y};
  const SourceLocation& robot_where = r.where;
  if (!inside(s.bounds, start)) throw ScenarioError(robot_where, "robot.start: " + point_text(start) + " is " + outside_bounds_text(s.bounds));
  for (std::size_t i = 0; i < s.route.waypoints.size(); ++i)
    if (!inside(s.bounds, s.route.waypoints[i]))
      throw ScenarioError(i < s.route.waypoint_where.size() ? s.route.waypoint_where[i] : s.route.where,
                          "route.waypoints[" + std::to_string(i) + "]: " + point_text(s.route.waypoints[i]) +
                                             " is " + outside_bounds_text(s.bounds));
  if (!s.route.waypoints.empty() && s.route.cruise_speed_mps > r.max_wheel_speed_mps)
    throw ScenarioError(s.route.where, "route.cruise_speed_mps: " + std::to_string(s.route.cruise_speed_mps) +
                                           " exceeds robot.max_wheel_speed_mps (" +
                                           std::to_string(r.max_wheel_speed_mps) + ")");

  // The camera runs only in the mission: a frame or video request without one would silently give nothing.
  for (const auto& [key, on] : {std::pair{"frames", s.run.outputs.frames}, std::pair{"video", s.run.outputs.video}})
    if (on && !s.mission)
      throw ScenarioError(s.run.outputs.where, std::string("run.outputs.") + key +
                                                   ": the camera runs only during a mission; add a mission: section");
  // A mote replies with its object's name cut to a HELLO's bytes: two that share them are one to the robot.
  for (std::size_t i = 0; i < s.objects.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.objects[i].is_smart() && s.objects[j].is_smart() &&
          core::protocol::hello_name(s.objects[i].name) == core::protocol::hello_name(s.objects[j].name))
        throw ScenarioError(s.objects[i].where,
                            "objects[" + std::to_string(i) + "].name: '" + s.objects[i].name + "' and '" +
                                s.objects[j].name + "' begin with the same " +
                                std::to_string(core::protocol::kMaxNameBytes) +
                                " bytes, the name a mote replies with; the robot could not tell them apart");
  // A range sensor's filter needs ranges to read, and a table sensor its table.
  if (s.slam.sensor.measures_range() && !s.radio.ranging.enabled)
    throw ScenarioError(s.slam.where, std::string("slam.sensor.kind: ") + core::ranging::to_string(s.slam.sensor.kind) +
                                          " reads ranges, and the robot's radio measures none; set radio.ranging.enabled: true "
                                          "or slam.sensor.kind: rssi");
  if (s.slam.sensor.kind == core::ranging::RangeSensorKind::kTable && s.slam.calibration_file.empty())
    throw ScenarioError(s.slam.where, "slam.sensor.kind: table reads its range sigma from a calibration table; give slam.calibration_file");
  if (s.mission) {
    std::vector<std::string> smart_names;
    for (const auto& o : s.objects)
      if (o.is_smart()) smart_names.push_back(o.name);
    for (const std::string& t : s.mission->targets)
      if (std::find(smart_names.begin(), smart_names.end(), t) == smart_names.end()) {
        std::string message = "mission.targets: " + core::common::quoted_value(t) + " is not the name of a smart object";
        if (const auto m = core::common::closest_match(t, smart_names)) message += " (did you mean '" + *m + "'?)";
        throw ScenarioError(s.mission->where, message);
      }
  }
}

}  // namespace smartobj::sim::scenario
