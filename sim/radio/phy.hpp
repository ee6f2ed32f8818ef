#pragma once
// IEEE 802.15.4 2.4 GHz O-QPSK PHY and CC2420 figures: timing, BER/PER, RSSI register, TX power table.
#include <array>
#include <cstdint>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "core/common/time.hpp"

namespace smartobj::sim::radio {

using core::common::Time;

inline constexpr Time kSymbol = Time::us(16);           // 62.5 ksymbol/s
inline constexpr Time kByteTime = Time::us(32);         // 2 symbols per byte, 250 kbit/s
inline constexpr Time kUnitBackoff = kSymbol * 20;      // aUnitBackoffPeriod
inline constexpr Time kCcaDuration = kSymbol * 8;       // CCA / RSSI averaging window (128 us)
inline constexpr Time kTurnaround = kSymbol * 12;       // aTurnaroundTime RX<->TX
inline constexpr std::size_t kShrBytes = 5;             // preamble 4 + SFD 1
inline constexpr std::size_t kPhrBytes = 1;
inline constexpr std::size_t kMaxPsduBytes = 127;
inline constexpr std::size_t kMacHeaderBytes = 11;      // TinyOS CC2420 header (length..AM type)
inline constexpr std::size_t kFcsBytes = 2;
inline constexpr double kBitRate = 250e3;

inline constexpr std::size_t psdu_bytes(std::size_t payload) { return kMacHeaderBytes + payload + kFcsBytes; }
inline constexpr std::size_t max_payload_bytes() { return kMaxPsduBytes - kMacHeaderBytes - kFcsBytes; }  // 114
// Whole frame on air: SHR + PHR + PSDU.
inline constexpr Time airtime(std::size_t payload) { return kByteTime * static_cast<std::int64_t>(kShrBytes + kPhrBytes + psdu_bytes(payload)); }
// Bits whose corruption loses the frame: PHR (length) + PSDU. The preamble is redundant by design.
inline constexpr std::size_t error_sensitive_bits(std::size_t payload) { return 8 * (kPhrBytes + psdu_bytes(payload)); }

// IEEE 802.15.4-2006 eq. (E.2), SINR linear: (8/15)(1/16) sum_{k=2..16} (-1)^k C(16,k) exp(20 SINR (1/k - 1)).
double oqpsk_ber(double sinr_linear);
// PER = 1 - (1 - BER)^bits.
double packet_error_rate(double sinr_linear, std::size_t bits);

inline double dbm_to_mw(double dbm) { return std::pow(10.0, dbm / 10.0); }
inline double mw_to_dbm(double mw) { return 10.0 * std::log10(mw); }

// Success probability of a frame of `bits` error-sensitive bits spread uniformly over [start, end), under
// a piecewise-constant interference: steps[i] = (from, mW) holds until the next step (or end). The first step
// must be at `start`. Returns log P(success) and the minimum SINR (linear) over the frame.
struct FrameOutcome {
  double log_success = 0.0;
  double min_sinr = 0.0;
};
FrameOutcome frame_success(double signal_mw, double noise_mw, const std::vector<std::pair<Time, double>>& steps,
                           Time start, Time end, std::size_t bits);

// CC2420 RSSI register for an input power averaged over 8 symbols: round(P - RSSI_OFFSET), clipped.
std::int8_t rssi_register(double power_dbm, double rssi_offset_dbm, int reg_min, int reg_max);

// CC2420 output power levels (dBm) and their TX currents (mA), datasheet table (PA_LEVEL 31 .. 3).
inline constexpr std::array<double, 8> kCc2420TxLevelsDbm{0, -1, -3, -5, -7, -10, -15, -25};
inline constexpr std::array<double, 8> kCc2420TxCurrentMa{17.4, 16.5, 15.2, 13.9, 12.5, 11.2, 9.9, 8.5};
// TX current for a level, or nullopt if `dbm` is not one of the CC2420 levels.
std::optional<double> cc2420_tx_current_ma(double dbm);

// Heuristic CC2420-like LQI: ~110 on a clean link down to ~50 near the sensitivity (chip correlation value).
std::uint8_t lqi_from_sinr_db(double sinr_db);

}  // namespace smartobj::sim::radio
