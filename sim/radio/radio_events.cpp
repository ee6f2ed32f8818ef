#include "sim/radio/radio_events.hpp"

namespace smartobj::sim::radio {

std::string_view to_string(LossReason r) {
  switch (r) {
    case LossReason::kBelowSensitivity: return "below_sensitivity";
    case LossReason::kCollision: return "collision";
    case LossReason::kBitErrors: return "bit_errors";
    case LossReason::kChannelAccessFailure: return "channel_access_failure";
    case LossReason::kReceiverAsleep: return "receiver_asleep";
    case LossReason::kReceiverTransmitting: return "receiver_transmitting";
    case LossReason::kInterference: return "interference";
    case LossReason::kCount: break;
  }
  return "?";
}

std::string_view to_string(RadioEventKind k) {
  switch (k) {
    case RadioEventKind::kTransmission: return "tx";
    case RadioEventKind::kReception: return "rx";
    case RadioEventKind::kLoss: return "loss";
  }
  return "?";
}

std::string_view to_string(RadioState s) {
  switch (s) {
    case RadioState::kSleep: return "sleep";
    case RadioState::kIdle: return "idle";
    case RadioState::kRx: return "rx";
    case RadioState::kTx: return "tx";
    case RadioState::kCount: break;
  }
  return "?";
}

std::uint64_t RadioStats::lost_total() const {
  std::uint64_t n = 0;
  for (auto v : losses) n += v;
  return n;
}

}  // namespace smartobj::sim::radio
