#pragma once
// Where a run's time went: wall and CPU time per component of the co-simulation, and the counts that
// explain them (timing.json). Filled by the co-simulator from its cost meter (sim/kernel/cost_meter.hpp).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace smartobj::sim::output {

struct ComponentCost {
  std::string name;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // the run thread's CPU time (worker threads, e.g. the renderer's, are not in it)
};

struct CostBreakdown {
  std::vector<ComponentCost> components;  // exclusive of one another: their wall times add up to the run's
  double cpu_time_s = 0.0;                // the run thread's CPU time over the simulation
  std::vector<std::pair<std::string, std::uint64_t>> counts;  // events dispatched, frames rendered, ...
};

}  // namespace smartobj::sim::output
