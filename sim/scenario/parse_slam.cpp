// The `slam:` section: the robot's range-only SLAM settings (their field list), and the calibration file.
#include <filesystem>

#include "core/common/quoted_value.hpp"
#include "core/ranging/calibration_table.hpp"
#include "sim/scenario/field_yaml.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

void parse_slam(const YAML::Node& node, const ParseContext& ctx, Slam& out) {
  MapReader map(node, "slam", ctx.file);
  out.where = map.location();
  read_fields(map, out);
  // An empty name (as the resolved scenario writes "no file") is no file.
  if (!out.calibration_file.empty()) {
    const std::string given = out.calibration_file;
    const std::filesystem::path p = std::filesystem::path(given).is_absolute() ? std::filesystem::path(given)
                                                                                : ctx.base_dir / given;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      throw ScenarioError(map.location_of("calibration_file"),
                          "slam.calibration_file: file not found: " + core::common::quoted_value(given) + " (looked for " + p.string() + ")");
    try {
      (void)core::ranging::CalibrationTable::from_csv_file(p.string());
    } catch (const core::ranging::CalibrationError& e) {
      throw ScenarioError(map.location_of("calibration_file"), std::string("slam.calibration_file: ") + e.what());
    }
    out.calibration_file = std::filesystem::weakly_canonical(p).string();
  }
  map.finish();
}

void parse_discovery(const YAML::Node& node, const ParseContext& ctx, core::robot::DiscoveryConfig& out) {
  MapReader map(node, "discovery", ctx.file);
  read_fields(map, out);
  map.finish();
}

}  // namespace smartobj::sim::scenario
