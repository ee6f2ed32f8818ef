#pragma once
// The run's fault schedule wired to its rig (sim/faults): none when the scenario has no `faults:`.
#include <memory>

#include "sim/cosim/run_rig.hpp"
#include "sim/faults/fault_injector.hpp"
#include "sim/output/event_log.hpp"

namespace smartobj::sim::cosim {

std::unique_ptr<faults::FaultInjector> make_fault_injector(RunRig& rig, output::EventLog& events);

}  // namespace smartobj::sim::cosim
