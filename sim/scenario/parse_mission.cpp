// The `mission:` section: what the robot is sent to find and how it searches (their field list), and how the
// smart objects' manufacturers built the descriptor clouds in their motes.
#include "sim/scenario/field_yaml.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

void parse_mission(const YAML::Node& node, const ParseContext& ctx, Mission& m) {
  // `mission: {}` (or an empty `mission:`) runs the mission with every default.
  if (node.IsNull()) return;
  MapReader map(node, "mission", ctx.file);
  m.where = map.location();
  read_fields(map, m);
  if (m.fuse_camera && m.localisation != core::robot::Localisation::kSlam)
    throw ScenarioError(map.location_of("fuse_camera"), "mission.fuse_camera: needs 'localisation: slam' (the fixes go into the SLAM map)");
  map.finish();
}

}  // namespace smartobj::sim::scenario
