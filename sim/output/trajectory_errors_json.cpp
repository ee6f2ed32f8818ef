#include "sim/output/trajectory_errors_json.hpp"

namespace smartobj::sim::output {

namespace {

nlohmann::ordered_json statistics_json(const core::io::ErrorStatistics& s) {
  if (s.count == 0) return nullptr;
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"max", s.max}};
}

}  // namespace

nlohmann::ordered_json trajectory_errors_json(const core::io::Trajectory& estimate, const core::io::Trajectory& truth) {
  const auto e = core::io::trajectory_errors(estimate, truth);
  if (!e) return nullptr;
  nlohmann::ordered_json j;
  j["ate"] = {{"translation_m", statistics_json(e->ate_translation_m)},
              {"heading_rad", statistics_json(e->ate_heading_rad)},
              {"poses", e->ate_translation_m.count}};
  j["rpe"] = {{"delta_m", e->rpe_delta_m},
              {"translation_m", statistics_json(e->rpe_translation_m)},
              {"heading_rad", statistics_json(e->rpe_heading_rad)},
              {"pairs", e->rpe_translation_m.count}};
  return j;
}

}  // namespace smartobj::sim::output
