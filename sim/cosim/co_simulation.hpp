#pragma once
// The co-simulation: builds the world, the ports and the robot's core software from a scenario, owns
// the one event queue, runs it, and scores the core's estimates against the truth it alone can see.
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "sim/output/run_record.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

struct RunConfig {
  std::optional<std::uint64_t> seed;        // overrides run.seed
  std::optional<double> duration_s;         // overrides run.duration_s
  std::string program_version = "smartobj";
  // Told about slow set-up work (descriptor clouds built) and a video codec fallback; may be null.
  std::ostream* progress = nullptr;
};

// The scenario with the options applied: what actually runs, and what scenario.yaml records.
scenario::Scenario resolve(scenario::Scenario scenario, const RunConfig& options);

class CoSimulation {
 public:
  CoSimulation(const scenario::Scenario& scenario, RunConfig options);
  ~CoSimulation();
  CoSimulation(const CoSimulation&) = delete;
  CoSimulation& operator=(const CoSimulation&) = delete;

  // Runs to the scenario's duration (or until the route is done) and returns the record; the record
  // points into this object's scenario, so keep the CoSimulation alive while writing it.
  output::RunRecord run();
  const scenario::Scenario& scenario() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smartobj::sim::cosim
