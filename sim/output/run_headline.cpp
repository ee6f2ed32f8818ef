#include "sim/output/run_headline.hpp"

#include <cstdio>

namespace smartobj::sim::output {

namespace {

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// "a m" for a metric that is a number, "none" for a null (nothing to average).
std::string metres(const nlohmann::ordered_json& v) {
  return v.is_number() ? format("%.2f m", v.get<double>()) : std::string("none");
}

int count(const nlohmann::ordered_json& section, const char* key) {
  return section.contains(key) && section[key].is_number_integer() ? section[key].get<int>() : 0;
}

std::string achieved(const nlohmann::ordered_json& m) {
  if (m.contains("mission") && m["mission"].is_object()) {
    const auto& mission = m["mission"];
    return std::to_string(count(mission, "correct")) + " of " + std::to_string(count(mission, "objects")) +
           " objects recognised on their own motes, " + std::to_string(count(mission, "false_labels")) +
           (count(mission, "false_labels") == 1 ? " false label" : " false labels") + "; mean error by radio " + metres(mission.value("mean_coarse_error_m", nlohmann::ordered_json())) +
           ", by camera " + metres(mission.value("mean_refined_error_m", nlohmann::ordered_json()));
  }
  const auto& slam = m.contains("slam") ? m["slam"] : nlohmann::ordered_json::object();
  return std::to_string(count(slam, "motes_initialised")) + " of " + std::to_string(count(slam, "motes_heard")) +
         " motes heard mapped, mean error " + metres(slam.value("mote_mean_error_m", nlohmann::ordered_json()));
}

}  // namespace

std::string run_headline(const output::RunRecord& record, double write_s) {
  const double sim_time = record.metrics.value("sim_time_s", 0.0);
  const double total = record.setup_wall_time_s + record.wall_time_s + write_s;
  return achieved(record.metrics) + "; " + format("%.1f s simulated in ", sim_time) + format("%.1f s wall", total) +
         format(" (set-up %.1f s, ", record.setup_wall_time_s) + format("simulation %.1f s, ", record.wall_time_s) +
         format("writing %.1f s)", write_s);
}

}  // namespace smartobj::sim::output
