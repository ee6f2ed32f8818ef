#pragma once
// One received packet reduced to what range-only SLAM needs: who sent it, when, and how loud it was.
// Kept in dBm (not a range) so that both update domains, and the log, start from the raw measurement; a
// ranging radio (UWB two-way ranging, time of flight) also reports the range it measured to the sender,
// which the filter reads instead when its sensor is of a range kind (ranging::RangeSensorModel).
#include <cstdint>
#include <optional>

#include "core/common/time.hpp"
#include "core/ports/radio.hpp"
#include "core/ranging/path_loss.hpp"

namespace smartobj::core::slam {

struct RangeObservation {
  core::common::Time time;
  std::uint16_t mote_id = 0;
  double rssi_dbm = 0.0;
  std::optional<double> range_m = std::nullopt;  // metres, from a ranging radio; none from a plain CC2420
};

// The gateway's received frame -> observation (register -> dBm by the model's RSSI offset).
inline RangeObservation observation_from_frame(const ports::ReceivedFrame& rx, const ranging::PathLossModel& model) {
  return {rx.time, rx.frame.source, model.dbm_from_register(rx.rssi_register), rx.range_m};
}

}  // namespace smartobj::core::slam
