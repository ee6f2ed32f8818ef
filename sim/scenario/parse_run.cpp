#include <cmath>

#include "sim/scenario/field_yaml.hpp"
#include "sim/scenario/parse_helpers.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

void parse_route(const YAML::Node& node, const ParseContext& ctx, Route& r) {
  MapReader map(node, "route", ctx.file);
  r.where = map.location();
  r.waypoints = parse_points(map.required_child("waypoints"), "route.waypoints", ctx.file, 1);
  read_fields(map, r);
  map.finish();
}

void parse_run(const YAML::Node& node, const ParseContext& ctx, Run& r) {
  MapReader map(node, "run", ctx.file);
  r.duration_s = map.number("duration_s", r.duration_s, kDurationRange);
  r.physics_step_s = map.number("physics_step_s", r.physics_step_s, Range{1e-4, 0.1});
  r.odometry_rate_hz = map.number("odometry_rate_hz", r.odometry_rate_hz, Range{0.1, 1000.0});
  r.controller_rate_hz = map.number("controller_rate_hz", r.controller_rate_hz, Range{0.1, 1000.0});
  r.seed = static_cast<std::uint64_t>(map.integer("seed", static_cast<std::int64_t>(r.seed), kSeedRange));
  if (const YAML::Node o = map.child("outputs")) {
    MapReader out(o, "run.outputs", ctx.file);
    r.outputs.where = out.location();
    read_fields(out, r.outputs);
    out.finish();
  }
  map.finish();
  // The physics step must divide whole nanoseconds evenly; anything else would drift.
  const double ns = r.physics_step_s * 1e9;
  if (std::abs(ns - std::round(ns)) > 1e-6)
    throw ScenarioError(map.location_of("physics_step_s"), "run.physics_step_s: expected a whole number of nanoseconds");
}

}  // namespace smartobj::sim::scenario
