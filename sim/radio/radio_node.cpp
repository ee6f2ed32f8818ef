#include "sim/radio/radio_node.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "sim/radio/medium.hpp"
#include "sim/radio/phy.hpp"

namespace smartobj::sim::radio {

using core::ports::SendStatus;
using kernel::Cost;
using kernel::CostMeter;

RadioNode::RadioNode(Medium& medium, std::uint32_t index, std::uint16_t address, PositionProvider position,
                     double tx_power_dbm)
    : medium_(medium),
      index_(index),
      address_(address),
      position_(std::move(position)),
      tx_power_dbm_(tx_power_dbm),
      tx_current_ma_(cc2420_tx_current_ma(tx_power_dbm).value_or(kCc2420TxCurrentMa[0])),
      csma_rng_(core::common::Rng::stream(medium.master_seed_, "radio.csma." + std::to_string(address))),
      state_since_(medium.sim_.now()),
      state_current_ma_(medium.config_.energy.rx_ma) {
  energy_.address = address;
}

void RadioNode::set_tx_power_dbm(double dbm) {
  const auto current = cc2420_tx_current_ma(dbm);
  if (!current)
    throw std::invalid_argument("radio node " + std::to_string(address_) + ": " + std::to_string(dbm) +
                                " dBm is not a CC2420 power level (0, -1, -3, -5, -7, -10, -15, -25)");
  tx_power_dbm_ = dbm;
  tx_current_ma_ = *current;
}

void RadioNode::set_receive_handler(std::function<void(const core::ports::ReceivedFrame&)> handler) {
  on_receive_ = std::move(handler);
}
void RadioNode::set_send_done_handler(std::function<void(SendStatus)> handler) { on_send_done_ = std::move(handler); }

void RadioNode::send(const core::ports::RadioFrame& frame) {
  if (frame.payload.size() > medium_.config_.phy.payload_bytes)
    throw std::invalid_argument("radio node " + std::to_string(address_) + ": payload of " +
                                std::to_string(frame.payload.size()) + " bytes exceeds phy.payload_bytes = " +
                                std::to_string(medium_.config_.phy.payload_bytes));
  if (!on_ || off_pending_) {
    ++medium_.stats_.radio_off;
    post_send_done(SendStatus::kRadioOff);
    return;
  }
  if (queue_.size() >= medium_.config_.mac.tx_queue_capacity) {
    ++medium_.stats_.queue_full;
    post_send_done(SendStatus::kQueueFull);
    return;
  }
  queue_.push_back(frame);
  queue_.back().source = address_;  // the hardware stamps its own address
  if (mac_ == Mac::kIdle) start_csma();
}

void RadioNode::start_csma() {
  nb_ = 0;
  be_ = medium_.config_.mac.min_be;
  schedule_backoff();
}

void RadioNode::schedule_backoff() {
  mac_ = Mac::kBackoff;
  const auto slots = static_cast<std::int64_t>(csma_rng_.uniform_int(std::uint64_t{1} << be_));
  mac_event_ = medium_.sim_.schedule_in(kUnitBackoff * slots, [this] {
    mac_ = Mac::kCca;
    mac_event_ = medium_.sim_.schedule_in(kCcaDuration, [this] {
      const CostMeter::Scope scope(cost_meter(), Cost::kRadio);
      on_cca_done();
    });
  });
}

void RadioNode::on_cca_done() {
  if (medium_.channel_power_dbm(index_) < medium_.config_.phy.cca_threshold_dbm) {
    // Going to TX ends whatever this node was receiving.
    medium_.abort_reception(index_, LossReason::kReceiverTransmitting);
    mac_ = Mac::kTurnaroundTx;
    set_state(RadioState::kIdle);
    mac_event_ = medium_.sim_.schedule_in(kTurnaround, [this] {
      const CostMeter::Scope scope(cost_meter(), Cost::kRadio);
      on_tx_start();
    });
    return;
  }
  ++nb_;
  be_ = std::min(be_ + 1, medium_.config_.mac.max_be);
  if (nb_ > medium_.config_.mac.max_csma_backoffs) {
    medium_.report_channel_access_failure(*this, queue_.front());
    mac_ = Mac::kIdle;
    finish_current(SendStatus::kChannelAccessFailure);
    return;
  }
  schedule_backoff();
}

void RadioNode::on_tx_start() {
  mac_ = Mac::kTransmitting;
  set_state(RadioState::kTx);
  medium_.begin_transmission(*this, queue_.front());
}

void RadioNode::on_tx_end() {
  queue_.pop_front();
  post_send_done(SendStatus::kSent);
  if (off_pending_) {
    off_pending_ = false;
    mac_ = Mac::kIdle;
    set_power(false);
    return;
  }
  mac_ = Mac::kTurnaroundRx;
  set_state(RadioState::kIdle);
  mac_event_ = medium_.sim_.schedule_in(kTurnaround, [this] {
    mac_ = Mac::kIdle;
    set_state(RadioState::kRx);
    if (!queue_.empty()) start_csma();
  });
}

void RadioNode::finish_current(SendStatus status) {
  queue_.pop_front();
  post_send_done(status);
  if (mac_ == Mac::kIdle && !queue_.empty()) start_csma();
}

void RadioNode::post_send_done(SendStatus status) {
  // Never call back into the core from inside send() or a medium loop: deliver as a separate event.
  medium_.sim_.schedule_in(Time::zero(), [this, status] {
    const CostMeter::Scope scope(cost_meter(), handler_cost_);
    if (on_send_done_) on_send_done_(status);
  });
}

void RadioNode::deliver(const core::ports::ReceivedFrame& frame) {
  medium_.sim_.schedule_in(Time::zero(), [this, frame] {
    const CostMeter::Scope scope(cost_meter(), handler_cost_);
    if (on_ && on_receive_) on_receive_(frame);
  });
}

void RadioNode::set_power(bool on) {
  if (on) {
    off_pending_ = false;
    if (on_) return;
    on_ = true;
    mac_ = Mac::kIdle;
    set_state(RadioState::kRx);
    return;
  }
  if (!on_) return;
  if (mac_ == Mac::kTransmitting) {
    off_pending_ = true;  // the frame is on the air already; the radio goes off when it ends
    return;
  }
  medium_.sim_.cancel(mac_event_);
  medium_.abort_reception(index_, LossReason::kReceiverAsleep);
  const std::size_t dropped = queue_.size();
  queue_.clear();
  for (std::size_t i = 0; i < dropped; ++i) {
    ++medium_.stats_.radio_off;
    post_send_done(SendStatus::kRadioOff);
  }
  on_ = false;
  mac_ = Mac::kIdle;
  set_state(RadioState::kSleep);
}

void RadioNode::set_state(RadioState s) {
  const Time now = medium_.sim_.now();
  const auto i = static_cast<std::size_t>(state_);
  const Time dt = now - state_since_;
  energy_.time_in_state[i] += dt;
  energy_.joules[i] += state_current_ma_ * 1e-3 * medium_.config_.energy.supply_v * dt.seconds();
  state_ = s;
  state_since_ = now;
  const auto& e = medium_.config_.energy;
  switch (s) {
    case RadioState::kSleep: state_current_ma_ = e.sleep_ma; break;
    case RadioState::kIdle: state_current_ma_ = e.idle_ma; break;
    case RadioState::kRx: state_current_ma_ = e.rx_ma; break;
    case RadioState::kTx: state_current_ma_ = tx_current_ma_; break;
    case RadioState::kCount: break;
  }
}

CostMeter* RadioNode::cost_meter() const { return medium_.sim_.cost_meter(); }

NodeEnergy RadioNode::energy(Time now) const {
  NodeEnergy out = energy_;
  const auto i = static_cast<std::size_t>(state_);
  const Time dt = now - state_since_;
  out.time_in_state[i] += dt;
  out.joules[i] += state_current_ma_ * 1e-3 * medium_.config_.energy.supply_v * dt.seconds();
  return out;
}

}  // namespace smartobj::sim::radio
