#include "sim/cosim/radio_report.hpp"

#include <string>

namespace smartobj::sim::cosim {

void log_radio_event(output::EventLog& log, const radio::RadioEvent& e) {
  constexpr auto kRadio = scenario::EventCategory::kRadio;
  if (!log.wants(kRadio)) return;
  nlohmann::ordered_json f;
  f["frame"] = e.frame_id;
  f["src"] = e.source;
  f["dst"] = e.destination;
  f["am"] = e.am_type;
  switch (e.kind) {
    case radio::RadioEventKind::kTransmission:
      f["bytes"] = e.payload_bytes;
      f["tx_dbm"] = e.tx_power_dbm;
      f["airtime_us"] = e.airtime.count_ns() / 1000;
      log.add(e.time, kRadio, "radio_tx", std::move(f));
      break;
    case radio::RadioEventKind::kReception:
      f["rx"] = e.receiver;
      f["power_dbm"] = e.power_dbm;
      f["sinr_db"] = e.sinr_db;
      f["rssi_register"] = e.rssi_register;
      log.add(e.time, kRadio, "radio_rx", std::move(f));
      break;
    case radio::RadioEventKind::kLoss:
      f["rx"] = e.receiver;
      f["reason"] = std::string(radio::to_string(e.reason));
      f["power_dbm"] = e.power_dbm;
      f["sinr_db"] = e.sinr_db;
      log.add(e.time, kRadio, "radio_loss", std::move(f));
      break;
  }
}

nlohmann::ordered_json radio_metrics(const radio::Medium& medium) {
  const radio::RadioStats& st = medium.stats();
  nlohmann::ordered_json m;
  m["sent"] = st.transmissions;
  m["received"] = st.receptions;
  nlohmann::ordered_json lost;
  for (std::size_t r = 0; r < static_cast<std::size_t>(radio::LossReason::kCount); ++r)
    // Only a run with a burst of interference has that reason: the others' metrics stay as they were.
    if (r != static_cast<std::size_t>(radio::LossReason::kInterference) || medium.has_injected_loss())
      lost[std::string(radio::to_string(static_cast<radio::LossReason>(r)))] = st.losses[r];
  m["lost"] = std::move(lost);
  m["lost_total"] = st.lost_total();
  m["queue_full"] = st.queue_full;
  nlohmann::ordered_json energy;
  for (const radio::NodeEnergy& e : medium.energy()) energy[std::to_string(e.address)] = e.total_joules();
  m["energy_j"] = std::move(energy);
  return m;
}

}  // namespace smartobj::sim::cosim
