#pragma once
// What the radio reports: one event per transmission, reception and loss (with its reason), counters, and
// energy per node per radio state. The lead's event log / metrics.json serialise these.
#include <array>
#include <cstdint>
#include <string_view>

#include "core/common/time.hpp"

namespace smartobj::sim::radio {

using core::common::Time;

enum class LossReason : std::size_t {
  kBelowSensitivity,      // mean + shadowing + fading + walls below the receiver's sensitivity
  kCollision,             // interference: SINR too low during the frame, or the receiver was locked on another
  kBitErrors,             // lost to thermal noise alone (would have failed without any interferer)
  kChannelAccessFailure,  // CSMA/CA gave up after macMaxCSMABackoffs busy CCAs (reported at the sender)
  kReceiverAsleep,        // radio off at the frame's start, or switched off during it
  kReceiverTransmitting,  // half duplex: transmitting or in turnaround at the start, or started to transmit during it
  kInterference,          // a fault's burst of interference (Medium::set_injected_loss) took a frame that would have arrived
  kCount
};
std::string_view to_string(LossReason r);

enum class RadioEventKind { kTransmission, kReception, kLoss };
std::string_view to_string(RadioEventKind k);

struct RadioEvent {
  RadioEventKind kind = RadioEventKind::kTransmission;
  Time time;                    // transmission: its start; reception/loss: when it was decided
  std::uint64_t frame_id = 0;   // unique per transmission attempt: links a loss/reception to its transmission
  std::uint16_t source = 0;
  std::uint16_t destination = 0;  // the frame's destination (0xFFFF broadcast)
  std::uint16_t receiver = 0;     // reception/loss: the node concerned (channel-access failure: the sender)
  std::uint8_t am_type = 0;
  std::size_t payload_bytes = 0;
  double tx_power_dbm = 0;
  Time airtime;                 // transmission only
  double power_dbm = 0;         // reception/loss: received signal power of this frame at the receiver
  double sinr_db = 0;           // reception/collision/bit errors: the minimum SINR over the frame
  std::int8_t rssi_register = 0;  // reception: what the CC2420 reports
  LossReason reason = LossReason::kCount;  // loss only
};

struct RadioStats {
  std::uint64_t transmissions = 0;  // frames put on the air
  std::uint64_t receptions = 0;     // frames delivered to an addressed receiver
  std::array<std::uint64_t, static_cast<std::size_t>(LossReason::kCount)> losses{};
  std::uint64_t queue_full = 0;     // send() refused: TX queue full
  std::uint64_t radio_off = 0;      // send() while off, or frames dropped when switched off
  std::uint64_t lost(LossReason r) const { return losses[static_cast<std::size_t>(r)]; }
  std::uint64_t lost_total() const;
};

enum class RadioState : std::size_t { kSleep, kIdle, kRx, kTx, kCount };
std::string_view to_string(RadioState s);

struct NodeEnergy {
  std::uint16_t address = 0;
  std::array<Time, static_cast<std::size_t>(RadioState::kCount)> time_in_state{};
  std::array<double, static_cast<std::size_t>(RadioState::kCount)> joules{};
  double total_joules() const { return joules[0] + joules[1] + joules[2] + joules[3]; }
};

}  // namespace smartobj::sim::radio
