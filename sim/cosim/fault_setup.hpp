#pragma once
// The run's fault schedule wired to its rig (sim/faults): none when the scenario has no `faults:`.
#include <functional>
#include <memory>

#include "sim/cosim/run_rig.hpp"
#include "sim/faults/fault_injector.hpp"
#include "sim/output/event_log.hpp"

namespace smartobj::sim::cosim {

// `on_object_moved` is told of every object a fault moves (its index in scenario.objects, its new pose).
std::unique_ptr<faults::FaultInjector> make_fault_injector(
    RunRig& rig, output::EventLog& events, std::function<void(std::size_t, const core::common::Pose2D&)> on_object_moved);

}  // namespace smartobj::sim::cosim
