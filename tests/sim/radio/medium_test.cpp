#include "sim/radio/medium.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <tuple>

#include "sim/radio/phy.hpp"

namespace smartobj::sim::radio {
namespace {

using core::common::Point2D;
using core::ports::RadioFrame;
using core::ports::ReceivedFrame;
using core::ports::SendStatus;
using namespace core::common::time_literals;

RadioConfig quiet_config() {
  RadioConfig c;
  c.channel.shadowing_sigma_db = 0;
  c.channel.fading_enabled = false;
  return c;
}

// Distance at which the mean received power (0 dBm TX) is `p_dbm`.
double distance_for(double p_dbm, const ChannelConfig& c = {}) {
  return c.reference_distance_m * std::pow(10.0, (c.reference_power_dbm - p_dbm) / (10.0 * c.path_loss_exponent));
}

RadioFrame frame_to(std::uint16_t dst, std::size_t bytes = 28) {
  RadioFrame f;
  f.destination = dst;
  f.am_type = 0x42;
  f.payload.assign(bytes, 0x5A);
  return f;
}

struct Rig {
  explicit Rig(RadioConfig c, std::uint64_t seed = 1) : streams(seed), medium(sim, c, streams) {}
  kernel::Simulator sim;
  kernel::RandomStreams streams;
  Medium medium;
};

// Sends `n` frames from a to b one after the other (each after the previous send-done).
void send_back_to_back(Rig& rig, RadioNode& a, std::uint16_t dst, int n) {
  auto left = std::make_shared<int>(n);
  a.set_send_done_handler([&a, dst, left](SendStatus) {
    if (--*left > 0) a.send(frame_to(dst));
  });
  a.send(frame_to(dst));
  rig.sim.run();
}

// PER measured on the simulated link matches 1 - (1 - BER)^bits at 7 SNRs (binomial 4-sigma band).
TEST(Medium, PacketErrorRateMatchesTheFormula) {
  for (double snr_db : {-3.0, -2.5, -2.0, -1.5, -1.0, -0.5, 0.0}) {
    RadioConfig c = quiet_config();
    c.phy.sensitivity_dbm = -120;
    Rig rig(c, 11);
    const double d = distance_for(c.phy.noise_floor_dbm + snr_db);
    auto& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
    auto& b = rig.medium.add_node(2, [d] { return Point2D{d, 0}; });
    int received = 0;
    b.set_receive_handler([&](const ReceivedFrame&) { ++received; });
    const int n = 3000;
    send_back_to_back(rig, a, 2, n);
    const double per = packet_error_rate(std::pow(10.0, snr_db / 10.0), error_sensitive_bits(28));
    const double measured = 1.0 - static_cast<double>(received) / n;
    EXPECT_NEAR(measured, per, 4.0 * std::sqrt(per * (1 - per) / n) + 1e-3) << "at SNR " << snr_db << " dB";
    EXPECT_EQ(rig.medium.stats().lost(LossReason::kBitErrors), static_cast<std::uint64_t>(n - received));
  }
}

TEST(Medium, RssiIsTheQuantisedReceivedPowerAndLqiIsHighOnAGoodLink) {
  RadioConfig c = quiet_config();
  Rig rig(c);
  const double d = distance_for(-70.3);
  auto& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
  auto& b = rig.medium.add_node(2, [d] { return Point2D{0, d}; });
  std::vector<ReceivedFrame> got;
  b.set_receive_handler([&](const ReceivedFrame& f) { got.push_back(f); });
  a.send(frame_to(2));
  rig.sim.run();
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].rssi_register, -25);  // round(-70.3 + 45) (noise adds ~1e-3 dB)
  EXPECT_EQ(got[0].frame.source, 1);
  EXPECT_GE(got[0].lqi, 105);
  EXPECT_GE(got[0].time, airtime(28) + Time::us(128 + 192));  // CCA + turnaround before the frame
}

TEST(Medium, RssiRegisterClipsToTheConfiguredRange) {
  RadioConfig c = quiet_config();
  c.phy.rssi_register_min = -20;  // a -70 dBm frame reads -25 unclipped
  c.phy.rssi_register_max = 0;    // a -38 dBm frame reads +7 unclipped
  Rig rig(c);
  auto& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
  auto& near = rig.medium.add_node(2, [] { return Point2D{0.5, 0}; });
  const double d = distance_for(-70.0);
  auto& far = rig.medium.add_node(3, [d] { return Point2D{-d, 0}; });
  std::int8_t reg_near = 99, reg_far = 99;
  near.set_receive_handler([&](const ReceivedFrame& f) { reg_near = f.rssi_register; });
  far.set_receive_handler([&](const ReceivedFrame& f) { reg_far = f.rssi_register; });
  a.send(frame_to(core::ports::kBroadcastAddress));
  rig.sim.run();
  EXPECT_EQ(reg_near, 0);
  EXPECT_EQ(reg_far, -20);
}

// CSMA/CA on a clear channel: start-to-air delay = U{0..7} x 320 us + CCA 128 us + turnaround 192 us,
// mean 1440 us. On a channel that is always busy: failure after 5 CCAs, mean
// (3.5 + 7.5 + 15.5 x 3) x 320 us + 5 x 128 us = 19040 us.
TEST(Medium, CsmaBackoffDelayMatchesTheAnalyticMean) {
  {
    Rig rig(quiet_config(), 5);
    auto& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
    std::vector<Time> starts;
    rig.medium.set_event_callback([&](const RadioEvent& e) {
      if (e.kind == RadioEventKind::kTransmission) starts.push_back(e.time);
    });
    const int n = 4000;
    double total_us = 0;
    for (int i = 0; i < n; ++i) {
      const Time sent = rig.sim.now();
      a.send(frame_to(core::ports::kBroadcastAddress));
      rig.sim.run();
      total_us += (starts.back() - sent).seconds() * 1e6;
    }
    // Uniform backoff of 8 values: sd 2.29 x 320 us; 4-sigma band on the mean.
    EXPECT_NEAR(total_us / n, 1440.0, 4 * 733.0 / std::sqrt(n));
  }
  {
    RadioConfig c = quiet_config();
    c.phy.cca_threshold_dbm = -120;  // the noise floor alone reads busy
    Rig rig(c, 6);
    auto& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
    const int n = 2000;
    double total_us = 0;
    int failures = 0;
    a.set_send_done_handler([&](SendStatus s) { failures += s == SendStatus::kChannelAccessFailure; });
    for (int i = 0; i < n; ++i) {
      const Time sent = rig.sim.now();
      a.send(frame_to(core::ports::kBroadcastAddress));
      rig.sim.run();
      total_us += (rig.sim.now() - sent).seconds() * 1e6;
    }
    EXPECT_EQ(failures, n);
    EXPECT_EQ(rig.medium.stats().lost(LossReason::kChannelAccessFailure), static_cast<std::uint64_t>(n));
    EXPECT_EQ(rig.medium.stats().transmissions, 0U);
    EXPECT_NEAR(total_us / n, 19040.0, 4 * 3000.0 / std::sqrt(n));
  }
}

// A sends to B; C, 60 m from A, cannot be heard by A's CCA (-80 dBm < -77 dBm) but reaches B at -74 dBm:
// the hidden terminal. Without C every frame arrives; with C streaming, collisions appear at B.
TEST(Medium, HiddenTerminalCausesCollisions) {
  for (bool with_hidden : {false, true}) {
    Rig rig(quiet_config(), 3);
    auto& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
    auto& b = rig.medium.add_node(2, [] { return Point2D{30, 0}; });
    auto& c = rig.medium.add_node(3, [] { return Point2D{60, 0}; });
    int at_b = 0;
    b.set_receive_handler([&](const ReceivedFrame& f) { at_b += f.frame.source == 1; });
    const int n = 300;
    if (with_hidden) {
      auto left = std::make_shared<int>(4 * n);
      c.set_send_done_handler([&c, left](SendStatus) {
        if (--*left > 0) c.send(frame_to(4));  // unicast to nobody: pure interference
      });
      c.send(frame_to(4));
    }
    send_back_to_back(rig, a, 2, n);
    const auto& s = rig.medium.stats();
    if (!with_hidden) {
      EXPECT_EQ(at_b, n);
      EXPECT_EQ(s.lost_total(), 0U);
    } else {
      EXPECT_LT(at_b, n * 9 / 10);
      EXPECT_GT(at_b, 0);
      EXPECT_GT(s.lost(LossReason::kCollision), static_cast<std::uint64_t>(n / 10));
      EXPECT_EQ(s.lost(LossReason::kChannelAccessFailure), 0U);  // A never hears C
    }
  }
}

TEST(Medium, LossReasonsForSleepingDistantAndTransmittingReceivers) {
  Rig rig(quiet_config());
  auto& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
  auto& b = rig.medium.add_node(2, [] { return Point2D{2, 0}; });
  rig.medium.add_node(3, [] { return Point2D{500, 0}; });
  std::vector<RadioEvent> events;
  rig.medium.set_event_callback([&](const RadioEvent& e) { events.push_back(e); });
  b.set_power(false);
  a.send(frame_to(core::ports::kBroadcastAddress));
  rig.sim.run();
  const auto& s = rig.medium.stats();
  EXPECT_EQ(s.lost(LossReason::kReceiverAsleep), 1U);
  EXPECT_EQ(s.lost(LossReason::kBelowSensitivity), 1U);
  int sends_done = 0;
  b.set_send_done_handler([&](SendStatus st) { sends_done += st == SendStatus::kRadioOff; });
  b.send(frame_to(1));
  rig.sim.run();
  EXPECT_EQ(sends_done, 1);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().kind, RadioEventKind::kTransmission);
}

TEST(Medium, EnergyIntegratesCurrentsPerState) {
  Rig rig(quiet_config());
  auto& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
  rig.sim.run_until(1_s);
  a.set_power(false);
  rig.sim.run_until(2_s);
  const NodeEnergy e = a.energy(rig.sim.now());
  EXPECT_NEAR(e.joules[static_cast<std::size_t>(RadioState::kRx)], 18.8e-3 * 3.0, 1e-12);
  EXPECT_NEAR(e.joules[static_cast<std::size_t>(RadioState::kSleep)], 20e-6 * 3.0, 1e-12);
  a.set_power(true);
  a.send(frame_to(core::ports::kBroadcastAddress));
  rig.sim.run();
  const NodeEnergy e2 = a.energy(rig.sim.now());
  EXPECT_EQ(e2.time_in_state[static_cast<std::size_t>(RadioState::kTx)], airtime(28));
  EXPECT_NEAR(e2.joules[static_cast<std::size_t>(RadioState::kTx)], 17.4e-3 * 3.0 * airtime(28).seconds(), 1e-12);
}

// Unicast: only the addressee gets the frame, but a bystander's receiver is still busy with it.
TEST(Medium, UnicastIsDeliveredToTheAddresseeOnly) {
  Rig rig(quiet_config());
  auto& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
  auto& b = rig.medium.add_node(2, [] { return Point2D{3, 0}; });
  auto& c = rig.medium.add_node(3, [] { return Point2D{0, 3}; });
  int at_b = 0, at_c = 0;
  b.set_receive_handler([&](const ReceivedFrame&) { ++at_b; });
  c.set_receive_handler([&](const ReceivedFrame&) { ++at_c; });
  a.send(frame_to(2));
  rig.sim.run();
  EXPECT_EQ(at_b, 1);
  EXPECT_EQ(at_c, 0);
  EXPECT_EQ(rig.medium.stats().receptions, 1U);
  EXPECT_EQ(rig.medium.stats().lost_total(), 0U);
}

// Same seed, same run: every event identical (time, ids, powers, reasons).
TEST(Medium, RunsAreAPureFunctionOfTheSeed) {
  auto run = [](std::uint64_t seed) {
    Rig rig(RadioConfig{}, seed);  // shadowing and fading on
    Point2D moving{0, 0};
    auto& a = rig.medium.add_node(1, [&] { return moving; });
    rig.medium.add_node(2, [] { return Point2D{20, 0}; });
    auto& c = rig.medium.add_node(3, [] { return Point2D{40, 0}; });
    std::vector<std::tuple<std::int64_t, std::uint64_t, int, double, std::size_t>> log;
    rig.medium.set_event_callback([&](const RadioEvent& e) {
      log.emplace_back(e.time.count_ns(), e.frame_id, static_cast<int>(e.kind), e.power_dbm,
                       static_cast<std::size_t>(e.reason));
      moving.x += 0.01;
    });
    auto left = std::make_shared<int>(200);
    c.set_send_done_handler([&c, left](SendStatus) {
      if (--*left > 0) c.send(frame_to(core::ports::kBroadcastAddress));
    });
    c.send(frame_to(core::ports::kBroadcastAddress));
    send_back_to_back(rig, a, 2, 200);
    return log;
  };
  const auto first = run(9);
  EXPECT_GT(first.size(), 400U);
  EXPECT_EQ(first, run(9));
  EXPECT_NE(first, run(10));
}

TEST(Medium, RejectsBadConfigurationAndAddresses) {
  kernel::Simulator sim;
  kernel::RandomStreams streams(1);
  RadioConfig bad;
  bad.phy.payload_bytes = 200;
  bad.phy.tx_power_dbm = -2;
  EXPECT_THROW(Medium(sim, bad, streams), std::invalid_argument);
  Medium m(sim, RadioConfig{}, streams);
  m.add_node(1, [] { return Point2D{}; });
  EXPECT_THROW(m.add_node(1, [] { return Point2D{}; }), std::invalid_argument);
  EXPECT_THROW(m.add_node(0xFFFF, [] { return Point2D{}; }), std::invalid_argument);
  EXPECT_THROW(m.node(1)->send(frame_to(2, 29)), std::invalid_argument);
  EXPECT_THROW(m.node(1)->set_tx_power_dbm(3), std::invalid_argument);
}

}  // namespace
}  // namespace smartobj::sim::radio
