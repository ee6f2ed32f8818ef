#pragma once
// Radio port: an IEEE 802.15.4 transceiver as TinyOS exposes it (Active Message frames). Used by the
// robot's gateway mote and by every smart object's mote alike. Payload bytes are untrusted input.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/common/time.hpp"

namespace smartobj::core::ports {

inline constexpr std::uint16_t kBroadcastAddress = 0xFFFF;

struct RadioFrame {
  std::uint16_t source = 0;
  std::uint16_t destination = kBroadcastAddress;
  std::uint8_t am_type = 0;           // TinyOS Active Message type: which protocol handler gets it
  std::vector<std::uint8_t> payload;  // at most the configured payload size (28 bytes by default)
};

struct ReceivedFrame {
  RadioFrame frame;
  core::common::Time time;   // end of reception
  std::int8_t rssi_register = 0;  // CC2420 RSSI_VAL: P[dBm] = RSSI_VAL + RSSI_OFFSET (about -45)
  std::uint8_t lqi = 0;
  // A ranging radio's measured distance to the sender (UWB two-way ranging, time of flight); none for the
  // CC2420, which measures power only.
  std::optional<double> range_m = std::nullopt;
};

enum class SendStatus { kSent, kChannelAccessFailure, kRadioOff, kQueueFull };

class Radio {
 public:
  virtual ~Radio() = default;
  virtual std::uint16_t address() const = 0;
  // Queues a frame for CSMA/CA transmission; the outcome arrives through the send-done handler.
  virtual void send(const RadioFrame& frame) = 0;
  virtual void set_receive_handler(std::function<void(const ReceivedFrame&)> handler) = 0;
  virtual void set_send_done_handler(std::function<void(SendStatus)> handler) = 0;
  // Off = asleep: nothing received, nothing sent, sleep current only.
  virtual void set_power(bool on) = 0;
};

}  // namespace smartobj::core::ports
