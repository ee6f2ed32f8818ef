#pragma once
// Everything a finished run leaves behind, gathered by the co-simulator and written by write_run().
// Keeping the record apart from the writer lets a batch runner or a test inspect a run without files.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/output/cost_breakdown.hpp"
#include "sim/output/event_log.hpp"
#include "sim/output/map_picture.hpp"
#include "core/io/trajectory.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::output {

struct RunRecord {
  const scenario::Scenario* scenario = nullptr;  // as run (seed and duration already applied)
  std::string program_version;
  core::io::Trajectory truth;
  core::io::Trajectory odometry;
  EventLog events;  // finished: its file (if any) is complete, outside any run directory until write_run()
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  MapContent map;                               // paths, motes, particle clouds (scenario filled in by the writer)
  std::map<std::string, std::string> extra_files;  // name -> content (CSV tables, logs, PNGs), deterministic
  // name -> a file already written during the run (camera frames, video): moved into the run directory.
  std::map<std::string, std::filesystem::path> staged_files;
  // Wall-clock figures: the only part of a run allowed to differ between identical runs.
  double setup_wall_time_s = 0.0;  // building the run: world, scene, descriptor clouds (built or read)
  double wall_time_s = 0.0;        // the simulation itself
  CostBreakdown costs;             // where wall_time_s went
};

// Writes the run directory atomically: scenario.yaml, truth.tum, odometry.tum, metrics.json, timing.json,
// map.png and the extra files; the event log's file and the staged files are moved in.
void write_run(const RunRecord& record, const std::string& out_dir);

}  // namespace smartobj::sim::output
