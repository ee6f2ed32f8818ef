#pragma once
// One CC2420 radio on the shared medium, as the core sees it (core::ports::Radio): a small TX queue served
// by unslotted IEEE 802.15.4 CSMA/CA (random backoff of 0..2^BE-1 unit backoffs, 8-symbol CCA, BE growing
// from macMinBE to macMaxBE, channel-access failure after macMaxCSMABackoffs busy CCAs), half duplex with
// 12-symbol turnarounds, no acknowledgements. Created by Medium::add_node; the medium owns it.
#include <cstdint>
#include <deque>
#include <functional>

#include "core/common/pose2d.hpp"
#include "core/common/rng.hpp"
#include "core/ports/radio.hpp"
#include "sim/kernel/cost_meter.hpp"
#include "sim/kernel/event_id.hpp"
#include "sim/radio/radio_events.hpp"

namespace smartobj::sim::radio {

class Medium;
using PositionProvider = std::function<core::common::Point2D()>;

class RadioNode final : public core::ports::Radio {
 public:
  RadioNode(Medium& medium, std::uint32_t index, std::uint16_t address, PositionProvider position, double tx_power_dbm);
  RadioNode(const RadioNode&) = delete;
  RadioNode& operator=(const RadioNode&) = delete;

  // core::ports::Radio
  std::uint16_t address() const override { return address_; }
  // A payload longer than the configured payload size is a programming error: std::invalid_argument.
  void send(const core::ports::RadioFrame& frame) override;
  void set_receive_handler(std::function<void(const core::ports::ReceivedFrame&)> handler) override;
  void set_send_done_handler(std::function<void(core::ports::SendStatus)> handler) override;
  void set_power(bool on) override;

  // Must be a CC2420 level (kCc2420TxLevelsDbm), else std::invalid_argument.
  void set_tx_power_dbm(double dbm);
  double tx_power_dbm() const { return tx_power_dbm_; }
  bool is_on() const { return on_; }
  core::common::Point2D position() const { return position_(); }
  std::size_t queued() const { return queue_.size(); }
  // Energy so far (time and joules per state), integrated up to `now`.
  NodeEnergy energy(Time now) const;
  // The component the owner's handlers (receive, send done) are charged to in the run's cost breakdown:
  // the radio by default (a smart object's firmware), the robot's logic for the robot's mote.
  void set_handler_cost(kernel::Cost cost) { handler_cost_ = cost; }

 private:
  friend class Medium;
  enum class Mac { kIdle, kBackoff, kCca, kTurnaroundTx, kTransmitting, kTurnaroundRx };

  void start_csma();
  void schedule_backoff();
  void on_cca_done();
  void on_tx_start();
  void on_tx_end();          // called by the medium when the frame left the antenna
  void finish_current(core::ports::SendStatus status);
  void post_send_done(core::ports::SendStatus status);
  void deliver(const core::ports::ReceivedFrame& frame);
  bool can_receive() const { return on_ && (mac_ == Mac::kIdle || mac_ == Mac::kBackoff || mac_ == Mac::kCca); }
  void set_state(RadioState s);
  RadioState state_now() const;
  kernel::CostMeter* cost_meter() const;

  Medium& medium_;
  std::uint32_t index_;
  std::uint16_t address_;
  PositionProvider position_;
  double tx_power_dbm_;
  double tx_current_ma_;
  core::common::Rng csma_rng_;

  bool on_ = true;
  bool off_pending_ = false;  // switched off during a transmission: goes off when it ends
  Mac mac_ = Mac::kIdle;
  int nb_ = 0;
  int be_ = 0;
  kernel::EventId mac_event_;
  std::deque<core::ports::RadioFrame> queue_;  // front() is the frame in service
  std::function<void(const core::ports::ReceivedFrame&)> on_receive_;
  std::function<void(core::ports::SendStatus)> on_send_done_;
  kernel::Cost handler_cost_ = kernel::Cost::kRadio;

  // Energy bookkeeping: the state since `state_since_`, and the totals before it.
  RadioState state_ = RadioState::kRx;
  Time state_since_;
  double state_current_ma_ = 0;
  NodeEnergy energy_;
};

}  // namespace smartobj::sim::radio
