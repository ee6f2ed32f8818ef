#include "sim/radio/phy.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace smartobj::sim::radio {
namespace {

// Reference values of the 802.15.4 O-QPSK BER formula, computed independently (Python, exact binomials).
TEST(Phy, BerMatchesTheStandardsFormula) {
  EXPECT_NEAR(oqpsk_ber(std::pow(10.0, -0.2)), 0.005196999567405193, 1e-12);
  EXPECT_NEAR(oqpsk_ber(1.0), 0.00016152668792294804, 1e-14);
  EXPECT_NEAR(oqpsk_ber(std::pow(10.0, 0.2)), 5.13139208876916e-07, 1e-17);
  EXPECT_DOUBLE_EQ(oqpsk_ber(0.0), 0.5);
  EXPECT_LE(oqpsk_ber(1e-6), 0.5);
  EXPECT_EQ(oqpsk_ber(100.0), 0.0);
}

TEST(Phy, PerFromBerAndFrameLength) {
  // A 28-byte TinyOS payload: PSDU 41 bytes + PHR = 336 error-sensitive bits.
  EXPECT_EQ(error_sensitive_bits(28), 336U);
  EXPECT_NEAR(packet_error_rate(std::pow(10.0, -0.1), 336), 0.3204109696479739, 1e-9);
  EXPECT_NEAR(packet_error_rate(1.0, 336), 0.052830628190598916, 1e-9);
  EXPECT_LT(packet_error_rate(1.0, 100), packet_error_rate(1.0, 336));
}

TEST(Phy, FrameTiming) {
  EXPECT_EQ(airtime(28), Time::us(32 * (6 + 41)));
  EXPECT_EQ(max_payload_bytes(), 114U);
  EXPECT_EQ(kUnitBackoff, Time::us(320));
  EXPECT_EQ(kTurnaround, Time::us(192));
}

TEST(Phy, RssiRegisterQuantisesInOneDbStepsAndClips) {
  EXPECT_EQ(rssi_register(-70.0, -45.0, -128, 127), -25);
  EXPECT_EQ(rssi_register(-70.4, -45.0, -128, 127), -25);
  EXPECT_EQ(rssi_register(-70.6, -45.0, -128, 127), -26);
  EXPECT_EQ(rssi_register(-300.0, -45.0, -128, 127), -128);
  EXPECT_EQ(rssi_register(+200.0, -45.0, -128, 127), 127);
  EXPECT_EQ(rssi_register(-99.0, -45.0, -55, 45), -54);
  EXPECT_EQ(rssi_register(-101.0, -45.0, -55, 45), -55);
  EXPECT_EQ(rssi_register(10.0, -45.0, -55, 45), 45);
}

TEST(Phy, Cc2420TxPowerTable) {
  EXPECT_DOUBLE_EQ(*cc2420_tx_current_ma(0), 17.4);
  EXPECT_DOUBLE_EQ(*cc2420_tx_current_ma(-25), 8.5);
  EXPECT_FALSE(cc2420_tx_current_ma(-2).has_value());
}

}  // namespace
}  // namespace smartobj::sim::radio

namespace smartobj::sim::radio {
namespace {

// Half the frame clean (SINR 3 dB), half under an interferer as strong as the noise (SINR 0 dB):
// P(success) = (1 - BER(3 dB))^(b/2) (1 - BER(0 dB))^(b/2).
TEST(Phy, FrameSuccessIntegratesBerOverInterferenceSegments) {
  const double noise = 1e-10, signal = 2e-10;
  const Time start = Time::us(1000), end = start + Time::us(1000);
  const std::vector<std::pair<Time, double>> steps{{start, 0.0}, {start + Time::us(500), 1e-10}};
  const FrameOutcome o = frame_success(signal, noise, steps, start, end, 336);
  const double expected = 168 * std::log1p(-oqpsk_ber(2.0)) + 168 * std::log1p(-oqpsk_ber(1.0));
  EXPECT_NEAR(o.log_success, expected, 1e-12);
  EXPECT_DOUBLE_EQ(o.min_sinr, 1.0);
  // No interference at all: the noise-only PER.
  const FrameOutcome clean = frame_success(signal, noise, {{start, 0.0}}, start, end, 336);
  EXPECT_NEAR(1.0 - std::exp(clean.log_success), packet_error_rate(2.0, 336), 1e-12);
}

}  // namespace
}  // namespace smartobj::sim::radio
