#include "sim/radio/medium.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/radio/phy.hpp"

namespace smartobj::sim::radio {

namespace {
RadioConfig checked(RadioConfig c) {
  const auto problems = validate(c);
  if (!problems.empty()) {
    std::string msg = "invalid radio configuration:";
    for (const auto& p : problems) msg += "\n  " + p;
    throw std::invalid_argument(msg);
  }
  return c;
}
}  // namespace

Medium::Medium(kernel::Simulator& sim, RadioConfig config, const kernel::RandomStreams& streams,
               std::vector<RadioWall> walls)
    : sim_(sim),
      config_(checked(std::move(config))),
      master_seed_(streams.master_seed()),
      walls_(std::move(walls)),
      channel_(config_.channel, walls_, streams.master_seed()),
      fading_rng_(streams.stream("radio.fading")),
      reception_rng_(streams.stream("radio.reception")),
      noise_mw_(dbm_to_mw(config_.phy.noise_floor_dbm)) {
  if (config_.ranging.enabled) ranging_.emplace(config_.ranging, master_seed_);
}

double Medium::device_gain_db(std::uint16_t address) const { return device_gain_db_.at(by_address_.at(address)); }

Medium::~Medium() = default;

RadioNode& Medium::add_node(std::uint16_t address, PositionProvider position) {
  if (address == core::ports::kBroadcastAddress)
    throw std::invalid_argument("radio node address 0xFFFF is the broadcast address");
  if (by_address_.count(address))
    throw std::invalid_argument("radio node address " + std::to_string(address) + " is used twice");
  if (!position) throw std::invalid_argument("radio node " + std::to_string(address) + " has no position provider");
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(std::make_unique<RadioNode>(*this, index, address, std::move(position), config_.phy.tx_power_dbm));
  phy_.emplace_back();
  by_address_[address] = index;
  device_gain_db_.push_back(radio::device_gain_db(config_.channel, master_seed_, address));
  if (ranging_) ranging_->add_node(address);
  return *nodes_.back();
}

RadioNode* Medium::node(std::uint16_t address) {
  const auto it = by_address_.find(address);
  return it == by_address_.end() ? nullptr : nodes_[it->second].get();
}

std::vector<NodeEnergy> Medium::energy() const {
  std::vector<NodeEnergy> out;
  out.reserve(nodes_.size());
  for (const auto& n : nodes_) out.push_back(n->energy(sim_.now()));
  return out;
}

double Medium::channel_power_dbm(std::uint32_t index) const { return mw_to_dbm(phy_[index].incoming_mw + noise_mw_); }

bool Medium::addressed_to(const core::ports::RadioFrame& f, std::uint32_t index) const {
  return f.destination == core::ports::kBroadcastAddress || f.destination == nodes_[index]->address();
}

void Medium::report_loss(const Transmission& tx, std::uint32_t receiver, double power_dbm, double sinr_db,
                         LossReason r) {
  ++stats_.losses[static_cast<std::size_t>(r)];
  if (!on_event_) return;
  RadioEvent e = event_about(RadioEventKind::kLoss, tx, nodes_[receiver]->address());
  e.power_dbm = power_dbm;
  e.sinr_db = sinr_db;
  e.reason = r;
  on_event_(e);
}

RadioEvent Medium::event_about(RadioEventKind kind, const Transmission& tx, std::uint16_t receiver) const {
  RadioEvent e;
  e.kind = kind;
  e.time = sim_.now();
  e.frame_id = tx.id;
  e.source = tx.frame.source;
  e.destination = tx.frame.destination;
  e.receiver = receiver;
  e.am_type = tx.frame.am_type;
  e.payload_bytes = tx.frame.payload.size();
  e.tx_power_dbm = tx.tx_power_dbm;
  return e;
}

void Medium::report_channel_access_failure(const RadioNode& sender, const core::ports::RadioFrame& frame) {
  Transmission attempt{next_tx_id_++, sender.index_, frame, sender.tx_power_dbm(), sim_.now(), sim_.now(), {}};
  report_loss(attempt, sender.index_, 0.0, 0.0, LossReason::kChannelAccessFailure);
}

void Medium::begin_transmission(RadioNode& sender, const core::ports::RadioFrame& frame) {
  const std::uint32_t s = sender.index_;
  const Time now = sim_.now();
  Transmission tx{next_tx_id_++, s, frame, sender.tx_power_dbm(), now, now + airtime(frame.payload.size()), {}};
  tx.rx_mw.assign(nodes_.size(), 0.0);
  const core::common::Point2D ps = sender.position();
  std::vector<double> rx_dbm(nodes_.size(), -1e9);
  for (std::uint32_t r = 0; r < nodes_.size(); ++r) {
    if (r == s) continue;
    rx_dbm[r] = channel_.received_power_dbm(tx.tx_power_dbm, sender.address(), ps, nodes_[r]->address(),
                                            nodes_[r]->position(), fading_rng_);
    if (config_.channel.device_gain_sigma_db > 0.0) rx_dbm[r] += device_gain_db_[s] + device_gain_db_[r];
    tx.rx_mw[r] = dbm_to_mw(rx_dbm[r]);
  }
  ++stats_.transmissions;
  if (on_event_) {
    RadioEvent e = event_about(RadioEventKind::kTransmission, tx, frame.destination);
    e.airtime = tx.end - tx.start;
    on_event_(e);
  }

  for (std::uint32_t r = 0; r < nodes_.size(); ++r) {
    if (r == s) continue;
    PhyState& ph = phy_[r];
    const double p_mw = tx.rx_mw[r];
    const double others_mw = ph.incoming_mw;  // every frame already on the air, as heard here
    ph.incoming_mw += p_mw;
    if (ph.rx) ph.rx->interference.emplace_back(now, std::max(0.0, ph.incoming_mw - ph.rx->signal_mw));
    const bool addressed = addressed_to(frame, r);
    const RadioNode& node = *nodes_[r];
    const double sinr_db = mw_to_dbm(p_mw) - mw_to_dbm(noise_mw_ + others_mw);
    if (!node.is_on()) {
      if (addressed) report_loss(tx, r, rx_dbm[r], sinr_db, LossReason::kReceiverAsleep);
    } else if (!node.can_receive()) {
      if (addressed) report_loss(tx, r, rx_dbm[r], sinr_db, LossReason::kReceiverTransmitting);
    } else if (rx_dbm[r] < config_.phy.sensitivity_dbm) {
      if (addressed) report_loss(tx, r, rx_dbm[r], sinr_db, LossReason::kBelowSensitivity);
    } else if (ph.rx) {
      // Locked on an earlier frame: this one is a collision at this receiver.
      if (addressed) report_loss(tx, r, rx_dbm[r], sinr_db, LossReason::kCollision);
    } else {
      ph.rx = Reception{tx.id, addressed, p_mw, rx_dbm[r], tx.start, tx.end, {{now, others_mw}}};
    }
  }
  const std::uint64_t id = tx.id;
  const Time end = tx.end;
  on_air_.push_back(std::move(tx));
  sim_.schedule_at(end, [this, id] {
    const kernel::CostMeter::Scope scope(sim_.cost_meter(), kernel::Cost::kRadio);
    end_transmission(id);
  });
}

void Medium::abort_reception(std::uint32_t index, LossReason reason) {
  PhyState& ph = phy_[index];
  if (!ph.rx) return;
  const Reception rec = std::move(*ph.rx);
  ph.rx.reset();
  if (!rec.addressed) return;
  for (const auto& tx : on_air_)
    if (tx.id == rec.tx_id) {
      report_loss(tx, index, rec.signal_dbm, 0.0, reason);
      return;
    }
}

void Medium::end_transmission(std::uint64_t tx_id) {
  const auto it = std::find_if(on_air_.begin(), on_air_.end(), [&](const Transmission& t) { return t.id == tx_id; });
  if (it == on_air_.end()) return;
  const Transmission tx = std::move(*it);
  on_air_.erase(it);
  const Time now = sim_.now();
  for (std::uint32_t r = 0; r < nodes_.size() && r < tx.rx_mw.size(); ++r) {
    if (r == tx.sender) continue;
    PhyState& ph = phy_[r];
    // Reset exactly to zero when the air is empty, so floating-point residue never accumulates.
    ph.incoming_mw = on_air_.empty() ? 0.0 : std::max(0.0, ph.incoming_mw - tx.rx_mw[r]);
    if (!ph.rx) continue;
    if (ph.rx->tx_id == tx_id) {
      finish_reception(r, tx);
    } else {
      ph.rx->interference.emplace_back(now, std::max(0.0, ph.incoming_mw - ph.rx->signal_mw));
    }
  }
  nodes_[tx.sender]->on_tx_end();
}

void Medium::finish_reception(std::uint32_t index, const Transmission& tx) {
  PhyState& ph = phy_[index];
  const Reception rec = std::move(*ph.rx);
  ph.rx.reset();
  if (!rec.addressed) return;  // address recognition drops it silently; it only kept the receiver busy

  const double bits = static_cast<double>(error_sensitive_bits(tx.frame.payload.size()));
  const Time rssi_from = rec.start + kByteTime * static_cast<std::int64_t>(kShrBytes);
  const Time rssi_to = rssi_from + kCcaDuration;
  const FrameOutcome outcome = frame_success(rec.signal_mw, noise_mw_, rec.interference, rec.start, rec.end,
                                             error_sensitive_bits(tx.frame.payload.size()));
  const double log_success = outcome.log_success;
  // RSSI: interference averaged over the 8 symbols after the SFD.
  double rssi_interference_mw_ns = 0.0;
  for (std::size_t i = 0; i < rec.interference.size(); ++i) {
    const Time from = rec.interference[i].first;
    const Time to = i + 1 < rec.interference.size() ? rec.interference[i + 1].first : rec.end;
    const Time a = std::max(from, rssi_from), b = std::min(to, rssi_to);
    if (b > a) rssi_interference_mw_ns += rec.interference[i].second * static_cast<double>((b - a).count_ns());
  }
  const double log_success_noise = bits * std::log1p(-oqpsk_ber(rec.signal_mw / noise_mw_));
  const double min_sinr_db = 10.0 * std::log10(outcome.min_sinr);

  const double u = reception_rng_.uniform();
  if (u >= std::exp(log_success)) {
    report_loss(tx, index, rec.signal_dbm, min_sinr_db,
                u >= std::exp(log_success_noise) ? LossReason::kBitErrors : LossReason::kCollision);
    return;
  }
  if (injected_loss_ && injected_loss_(nodes_[index]->address(), nodes_[index]->position())) {
    report_loss(tx, index, rec.signal_dbm, min_sinr_db, LossReason::kInterference);
    return;
  }
  const double rssi_mw =
      rec.signal_mw + noise_mw_ + rssi_interference_mw_ns / static_cast<double>(kCcaDuration.count_ns());
  core::ports::ReceivedFrame rf;
  rf.frame = tx.frame;
  rf.time = sim_.now();
  rf.rssi_register = rssi_register(mw_to_dbm(rssi_mw), config_.phy.rssi_offset_dbm, config_.phy.rssi_register_min,
                                   config_.phy.rssi_register_max);
  rf.lqi = lqi_from_sinr_db(min_sinr_db);
  if (ranging_)
    rf.range_m = ranging_->measure(nodes_[tx.sender]->address(), nodes_[index]->address(),
                                   core::common::distance(nodes_[tx.sender]->position(), nodes_[index]->position()));
  ++stats_.receptions;
  if (on_event_) {
    RadioEvent e = event_about(RadioEventKind::kReception, tx, nodes_[index]->address());
    e.power_dbm = rec.signal_dbm;
    e.sinr_db = min_sinr_db;
    e.rssi_register = rf.rssi_register;
    on_event_(e);
  }
  nodes_[index]->deliver(rf);
}

}  // namespace smartobj::sim::radio
