#include <cmath>

#include "core/io/run_directory.hpp"
#include "sim/output/run_record.hpp"
#include "sim/scenario/write_scenario.hpp"

namespace smartobj::sim::output {

void write_run(const RunRecord& record, const std::string& out_dir) {
  const scenario::Scenario& s = *record.scenario;
  core::io::RunDirectory dir(out_dir);
  dir.write_text("scenario.yaml", scenario::write_scenario_yaml(s, {record.program_version, s.run.seed}));
  dir.write_text("truth.tum", core::io::to_tum(record.truth));
  dir.write_text("odometry.tum", core::io::to_tum(record.odometry));
  if (record.events.has_file()) record.events.copy_to(dir.file(record.events.file_name()));
  dir.write_text("metrics.json", record.metrics.dump(2) + "\n");
  nlohmann::ordered_json timing;
  timing["setup_wall_time_s"] = record.setup_wall_time_s;
  timing["wall_time_s"] = record.wall_time_s;
  const double sim_time = record.metrics.value("sim_time_s", 0.0);
  if (record.wall_time_s > 0) timing["real_time_factor"] = sim_time / record.wall_time_s;
  else timing["real_time_factor"] = nullptr;
  timing["cpu_time_s"] = record.costs.cpu_time_s;
  nlohmann::ordered_json components = nlohmann::ordered_json::object();
  for (const ComponentCost& c : record.costs.components)
    components[c.name] = {{"wall_s", c.wall_s},
                          {"cpu_s", c.cpu_s},
                          {"share", record.wall_time_s > 0 ? c.wall_s / record.wall_time_s : 0.0}};
  timing["components"] = components;
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  for (const auto& [name, n] : record.costs.counts) counts[name] = n;
  timing["counts"] = counts;
  dir.write_text("timing.json", timing.dump(2) + "\n");
  for (const auto& [name, content] : record.extra_files) dir.write_text(name, content);
  for (const auto& [name, source] : record.staged_files) dir.move_in(name, source);
  if (s.run.outputs.map_png) {
    MapContent map = record.map;
    map.scenario = &s;
    write_map_png(map, dir.file("map.png").string());
  }
  dir.commit();
}

}  // namespace smartobj::sim::output
