// The `slam:` section: the robot's discovery and range-only SLAM settings.
#include <filesystem>

#include "core/ranging/calibration_table.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

void parse_slam(const YAML::Node& node, const ParseContext& ctx, Slam& out) {
  MapReader map(node, "slam", ctx.file);
  out.where = map.location();
  const std::string init = map.string("init", "particle_filter");
  if (init == "particle_filter") out.init = core::slam::InitMethod::kParticleFilter;
  else if (init == "trilateration") out.init = core::slam::InitMethod::kTrilateration;
  else
    throw ScenarioError(map.location_of("init"), "slam.init: expected 'particle_filter' or 'trilateration', got '" + init + "'");
  const std::string domain = map.string("domain", "db");
  if (domain == "db") out.domain = core::slam::MeasurementDomain::kDb;
  else if (domain == "range") out.domain = core::slam::MeasurementDomain::kRange;
  else throw ScenarioError(map.location_of("domain"), "slam.domain: expected 'db' or 'range', got '" + domain + "'");
  out.sigma_db = map.number("sigma_db", out.sigma_db, Range{0.1, 30.0});
  out.median_window = static_cast<int>(map.integer("median_window", out.median_window, Range{1, 31}));
  out.gate_nis = map.number("gate_nis", out.gate_nis, Range{0.0, 1e6});
  out.particles = static_cast<int>(map.integer("particles", out.particles, Range{50, 1'000'000}));
  out.hello_period_s = map.number("hello_period_s", out.hello_period_s, Range{0.05, 600.0});
  out.wall_losses = map.boolean("wall_losses", out.wall_losses);
  out.shadowing_decorrelation_m =
      map.number("shadowing_decorrelation_m", out.shadowing_decorrelation_m, Range{0.0, 1000.0});
  out.track_shadowing = map.boolean("track_shadowing", out.track_shadowing);
  out.independent_noise_db = map.number("independent_noise_db", out.independent_noise_db, Range{0.1, 30.0});
  out.ambiguity_margin = map.number("ambiguity_margin", out.ambiguity_margin, Range{0.0, 1000.0});
  out.reinitialise = map.boolean("reinitialise", out.reinitialise);
  out.rival_margin = map.number("rival_margin", out.rival_margin, Range{0.0, 1000.0});
  out.pending_from_grid = map.boolean("pending_from_grid", out.pending_from_grid);
  out.curvature_bias_sigma_rad_per_m =
      map.number("curvature_bias_sigma_rad_per_m", out.curvature_bias_sigma_rad_per_m, Range{0.0, 1.0});
  out.turn_scale_bias_sigma = map.number("turn_scale_bias_sigma", out.turn_scale_bias_sigma, Range{0.0, 0.5});
  if (map.has("calibration_file")) {
    const std::string given = map.string("calibration_file", "");
    const std::filesystem::path p = std::filesystem::path(given).is_absolute() ? std::filesystem::path(given)
                                                                                : ctx.base_dir / given;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      throw ScenarioError(map.location_of("calibration_file"),
                          "slam.calibration_file: file not found: '" + given + "' (looked for " + p.string() + ")");
    try {
      (void)core::ranging::CalibrationTable::from_csv_file(p.string());
    } catch (const core::ranging::CalibrationError& e) {
      throw ScenarioError(map.location_of("calibration_file"), std::string("slam.calibration_file: ") + e.what());
    }
    out.calibration_file = std::filesystem::weakly_canonical(p).string();
  } else {
    map.child("calibration_file");
  }
  map.finish();
}

}  // namespace smartobj::sim::scenario
