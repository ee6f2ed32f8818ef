#include "sim/scenario/sigma_table_file.hpp"

#include <system_error>

#include "core/common/quoted_value.hpp"
#include "core/ranging/calibration_table.hpp"
#include "sim/scenario/scenario_error.hpp"

namespace smartobj::sim::scenario {

void resolve_sigma_table_file(const MapReader& map, const std::string& key, const std::filesystem::path& base_dir,
                              std::string& file) {
  if (file.empty()) return;
  const std::string given = file;
  const std::string what = map.path() + "." + key;
  const std::filesystem::path p = std::filesystem::path(given).is_absolute() ? std::filesystem::path(given)
                                                                              : base_dir / given;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    throw ScenarioError(map.location_of(key), what + ": file not found: " + core::common::quoted_value(given) +
                                                  " (looked for " + p.string() + ")");
  try {
    (void)core::ranging::CalibrationTable::from_csv_file(p.string());
  } catch (const core::ranging::CalibrationError& e) {
    throw ScenarioError(map.location_of(key), what + ": " + e.what());
  }
  file = std::filesystem::weakly_canonical(p).string();
}

}  // namespace smartobj::sim::scenario
