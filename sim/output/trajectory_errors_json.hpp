#pragma once
// The trajectory errors of core/io/trajectory_metrics.hpp as a metrics.json section, shared by `run` and
// `replay` so both name the figures alike.
#include <nlohmann/json.hpp>

#include "core/io/trajectory_metrics.hpp"

namespace smartobj::sim::output {

// {"ate": {"translation_m": {rmse, mean, median, max}, "heading_rad": {...}, "poses": n},
//  "rpe": {"delta_m": d, "translation_m": {...}, "heading_rad": {...}, "pairs": n}}; null when no estimate
// falls within the truth's time span.
nlohmann::ordered_json trajectory_errors_json(const core::io::Trajectory& estimate, const core::io::Trajectory& truth);

}  // namespace smartobj::sim::output
