#include "sim/batch/run_single.hpp"

#include "sim/cosim/co_simulation.hpp"
#include "sim/output/run_record.hpp"

namespace smartobj::sim::batch {

void run_single(const SingleRun& run, const scenario::LoadConfig& options) {
  const scenario::Scenario s = load_variant(run.scenario_path, run.settings, options);
  cosim::CoSimulation cosim(s, {run.seed, run.duration_s, run.program_version});
  const output::RunRecord record = cosim.run();
  output::write_run(record, run.out_dir);
}

}  // namespace smartobj::sim::batch
