#include "sim/radio/phy.hpp"

#include <algorithm>
#include <cmath>

namespace smartobj::sim::radio {

double oqpsk_ber(double sinr) {
  // Binomial coefficients C(16, k) for k = 0..16.
  static constexpr std::array<double, 17> kC16{1,    16,    120,   560,   1820, 4368, 8008, 11440, 12870,
                                               11440, 8008, 4368, 1820, 560,  120,  16,   1};
  if (!(sinr > 0.0)) return 0.5;
  double sum = 0.0;
  for (int k = 2; k <= 16; ++k) {
    const double term = kC16[k] * std::exp(20.0 * sinr * (1.0 / k - 1.0));
    sum += (k % 2 == 0) ? term : -term;
  }
  // The alternating sum cancels badly at very low SINR; the BER cannot exceed 1/2 nor go negative.
  return std::clamp(sum * (8.0 / 15.0) * (1.0 / 16.0), 0.0, 0.5);
}

double packet_error_rate(double sinr, std::size_t bits) {
  const double ber = oqpsk_ber(sinr);
  // log1p keeps precision when BER is tiny and bits is large.
  return 1.0 - std::exp(static_cast<double>(bits) * std::log1p(-ber));
}

FrameOutcome frame_success(double signal_mw, double noise_mw, const std::vector<std::pair<Time, double>>& steps,
                           Time start, Time end, std::size_t bits) {
  FrameOutcome out{0.0, signal_mw / noise_mw};
  const double frame_ns = static_cast<double>((end - start).count_ns());
  bool any = false;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Time from = std::max(steps[i].first, start);
    const Time to = std::min(i + 1 < steps.size() ? steps[i + 1].first : end, end);
    if (to <= from) continue;
    const double sinr = signal_mw / (noise_mw + steps[i].second);
    out.min_sinr = any ? std::min(out.min_sinr, sinr) : sinr;
    any = true;
    out.log_success += static_cast<double>(bits) * static_cast<double>((to - from).count_ns()) / frame_ns *
                       std::log1p(-oqpsk_ber(sinr));
  }
  return out;
}

std::int8_t rssi_register(double power_dbm, double rssi_offset_dbm, int reg_min, int reg_max) {
  const double v = std::round(power_dbm - rssi_offset_dbm);
  const double lo = std::max(reg_min, -128), hi = std::min(reg_max, 127);
  return static_cast<std::int8_t>(std::clamp(v, lo, hi));
}

std::optional<double> cc2420_tx_current_ma(double dbm) {
  for (std::size_t i = 0; i < kCc2420TxLevelsDbm.size(); ++i)
    if (std::abs(kCc2420TxLevelsDbm[i] - dbm) < 1e-9) return kCc2420TxCurrentMa[i];
  return std::nullopt;
}

std::uint8_t lqi_from_sinr_db(double sinr_db) {
  return static_cast<std::uint8_t>(std::clamp(std::round(50.0 + 6.0 * sinr_db), 50.0, 110.0));
}

}  // namespace smartobj::sim::radio
