#pragma once
// The one line `smartobj run` ends a run with: what the run achieved (objects recognised on their own motes,
// metrics.json's `correct`, or motes mapped), how far off its estimates are, and where its wall time went.
#include <string>

#include "sim/output/run_record.hpp"

namespace smartobj::sim::output {

// `write_s`: the wall time spent writing the run directory.
std::string run_headline(const output::RunRecord& record, double write_s);

}  // namespace smartobj::sim::output
