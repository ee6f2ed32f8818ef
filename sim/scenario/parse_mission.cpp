// The `mission:` section: what the robot is sent to find and how it searches, and how the smart
// objects' manufacturers built the descriptor clouds in their motes.
#include "sim/scenario/parse_helpers.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

void parse_descriptors(const YAML::Node& node, const ParseContext& ctx, DescriptorSettings& d) {
  MapReader map(node, "mission.descriptors", ctx.file);
  const std::string method = map.string("method", std::string(core::vision::method_name(d.method)));
  if (!core::vision::parse_method(method, d.method))
    throw ScenarioError(map.location_of("method"),
                        "mission.descriptors.method: expected mobif, sift, orb or akaze, got '" + method + "'");
  if (const YAML::Node list = map.child("distances_m")) {
    expect_sequence(list, "mission.descriptors.distances_m", ctx.file);
    if (list.size() == 0) fail_at(list, ctx.file, "mission.descriptors.distances_m: expected at least one distance");
    d.distances_m.clear();
    for (const auto& v : list)
      d.distances_m.push_back(to_number(v, "mission.descriptors.distances_m", ctx.file, Range{0.3, 20.0}));
  }
  d.step_rad = read_angle(map, "step", d.step_rad);
  if (!(d.step_rad >= 0.087 && d.step_rad <= 3.1416))
    throw ScenarioError(map.location_of(map.has("step") ? "step" : "step_deg"),
                        "mission.descriptors.step: expected 5 to 180 degrees between reference views");
  d.budget_bytes = static_cast<std::size_t>(
      map.integer("budget_bytes", static_cast<std::int64_t>(d.budget_bytes), Range{1024, 1024 * 1024}));
  map.finish();
}

}  // namespace

void parse_mission(const YAML::Node& node, const ParseContext& ctx, Mission& m) {
  // `mission: {}` (or an empty `mission:`) runs the mission with every default.
  if (node.IsNull()) return;
  MapReader map(node, "mission", ctx.file);
  m.where = map.location();
  if (const YAML::Node list = map.child("targets")) {
    expect_sequence(list, "mission.targets", ctx.file);
    for (const auto& v : list) m.targets.push_back(to_string(v, "mission.targets", ctx.file));
  }
  m.floor_plan = map.boolean("floor_plan", m.floor_plan);
  m.explore_timeout_s = map.number("explore_timeout_s", m.explore_timeout_s, Range{1.0, 1e6});
  m.search_radius_m = map.number("search_radius_m", m.search_radius_m, Range{0.5, 10.0});
  m.standoff_m = map.number("standoff_m", m.standoff_m, Range{0.5, 5.0});
  m.scan_turn_rate_rad_s = read_angle(map, "scan_turn_rate", m.scan_turn_rate_rad_s);  // per second
  if (!(m.scan_turn_rate_rad_s >= 0.017 && m.scan_turn_rate_rad_s <= 3.1416))
    throw ScenarioError(map.location_of(map.has("scan_turn_rate") ? "scan_turn_rate" : "scan_turn_rate_deg"),
                        "mission.scan_turn_rate: expected 1 to 180 degrees per second");
  m.scan_half_width_rad = read_angle(map, "scan_half_width", m.scan_half_width_rad);
  m.scan_frame_spacing_rad = read_angle(map, "scan_frame_spacing", m.scan_frame_spacing_rad);
  if (!(m.scan_frame_spacing_rad >= 0.0 && m.scan_frame_spacing_rad <= 0.5236))
    throw ScenarioError(map.location_of(map.has("scan_frame_spacing") ? "scan_frame_spacing" : "scan_frame_spacing_deg"),
                        "mission.scan_frame_spacing: expected 0 to 30 degrees");
  if (!(m.scan_half_width_rad >= 0.17 && m.scan_half_width_rad <= 3.1416))
    throw ScenarioError(map.location_of(map.has("scan_half_width") ? "scan_half_width" : "scan_half_width_deg"),
                        "mission.scan_half_width: expected 10 to 180 degrees");
  m.viewpoints = static_cast<int>(map.integer("viewpoints", m.viewpoints, Range{1, 16}));
  m.retry_moved_m = map.number("retry_moved_m", m.retry_moved_m, Range{0.0, 100.0});
  m.not_seen_radius_m = map.number("not_seen_radius_m", m.not_seen_radius_m, Range{0.0, 100.0});
  m.max_learned_detour_m = map.number("max_learned_detour_m", m.max_learned_detour_m, Range{0.0, 1000.0});
  m.phase_timeout_s = map.number("phase_timeout_s", m.phase_timeout_s, Range{1.0, 1e5});
  m.sleep_s = map.number("sleep_s", m.sleep_s, Range{0.0, 3600.0});
  m.refine_frames = static_cast<int>(map.integer("refine_frames", m.refine_frames, Range{1, 50}));
  m.localisation = read_localisation(map, m.localisation);
  m.fuse_camera = map.boolean("fuse_camera", m.fuse_camera);
  if (m.fuse_camera && m.localisation != core::robot::Localisation::kSlam)
    throw ScenarioError(map.location_of("fuse_camera"), "mission.fuse_camera: needs 'localisation: slam' (the fixes go into the SLAM map)");
  m.floor_compass = map.boolean("floor_compass", m.floor_compass);
  m.floor_grid_angle_rad = read_angle(map, "floor_grid_angle", m.floor_grid_angle_rad);
  if (!(std::abs(m.floor_grid_angle_rad) <= 3.1416))
    throw ScenarioError(map.location_of(map.has("floor_grid_angle") ? "floor_grid_angle" : "floor_grid_angle_deg"),
                        "mission.floor_grid_angle: expected -180 to 180 degrees");
  m.compass_period_s = map.number("compass_period_s", m.compass_period_s, Range{0.05, 3600.0});
  if (const YAML::Node d = map.child("descriptors")) parse_descriptors(d, ctx, m.descriptors);
  map.finish();
}

}  // namespace smartobj::sim::scenario
