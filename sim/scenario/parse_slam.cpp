// The `slam:` section: the robot's range-only SLAM settings (their field list), and the calibration file.
#include "sim/scenario/field_yaml.hpp"
#include "sim/scenario/section_parsers.hpp"
#include "sim/scenario/sigma_table_file.hpp"

namespace smartobj::sim::scenario {

void parse_slam(const YAML::Node& node, const ParseContext& ctx, Slam& out) {
  MapReader map(node, "slam", ctx.file);
  out.where = map.location();
  read_fields(map, out);
  resolve_sigma_table_file(map, "calibration_file", ctx.base_dir, out.calibration_file);
  map.finish();
}

void parse_discovery(const YAML::Node& node, const ParseContext& ctx, core::robot::DiscoveryConfig& out) {
  MapReader map(node, "discovery", ctx.file);
  read_fields(map, out);
  map.finish();
}

}  // namespace smartobj::sim::scenario
