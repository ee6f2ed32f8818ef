#pragma once
// The radio's part of a run's outputs: each radio event as an event-log line, and the `radio` metrics.
#include <nlohmann/json.hpp>

#include "sim/output/event_log.hpp"
#include "sim/radio/medium.hpp"

namespace smartobj::sim::cosim {

void log_radio_event(output::EventLog& log, const radio::RadioEvent& e);
// {sent, received, lost: {reason: count}, lost_total, energy_j: {"<address>": joules}}
nlohmann::ordered_json radio_metrics(const radio::Medium& medium);

}  // namespace smartobj::sim::cosim
