// The simulated ranging radio and device spread (sim/radio/ranging_radio.hpp): the ranges a receiver gets
// have the configured scale, bias, noise and outlier rate; each node's errors are its own stream's, so they
// do not depend on the order nodes join; a medium without ranging reports no range; the device gain spread
// shifts a link's power by its two ends' offsets.
#include "sim/radio/ranging_radio.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>

#include "sim/radio/medium.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::radio {
namespace {

using core::common::Point2D;

struct ErrorMoments {
  double mean = 0.0;
  double sigma = 0.0;
};

// The mean and sigma of n ranges from node 0 to node 1 at true distance d, less `truth`.
ErrorMoments range_errors(RangingRadio& r, double d, double truth, int n) {
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double e = r.measure(0, 1, d) - truth;
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(sum_sq / n - mean * mean)};
}

TEST(RangingRadio, RangesHaveTheConfiguredScaleBiasNoiseAndOutliers) {
  RangingConfig c;
  c.enabled = true;
  c.sigma_m = 0.1;
  c.sigma_per_m = 0.005;
  c.scale = 0.05;
  c.bias_m = 0.3;
  const double d = 40.0, sigma = 0.1 + 0.005 * d, truth = 1.05 * d + 0.3;
  const int n = 20000;
  {
    RangingRadio r(c, 7);
    r.add_node(0);
    r.add_node(1);
    const ErrorMoments e = range_errors(r, d, truth, n);
    EXPECT_NEAR(e.mean, 0.0, 4.0 * sigma / std::sqrt(n));
    EXPECT_NEAR(e.sigma, sigma, 0.03 * sigma);
  }
  c.outlier_probability = 0.1;
  c.outlier_max_m = 8.0;
  RangingRadio r(c, 7);
  r.add_node(0);
  r.add_node(1);
  int far = 0;
  for (int i = 0; i < n; ++i) far += r.measure(0, 1, d) - truth > 5.0 * sigma;
  // Outliers over-read by U(0, 8 m): those beyond 5 sigma are the share of them past 1.5 m.
  const double expected = 0.1 * n * (1.0 - 5.0 * sigma / 8.0);
  EXPECT_NEAR(far, expected, 4.0 * std::sqrt(expected));
}

// A measured table of sigma by distance replaces sigma_m + sigma_per_m d: the noise follows it, interpolated
// between rows and held beyond the last.
TEST(RangingRadio, ASigmaTableSetsTheNoiseAtEachDistance) {
  const smartobj::test::ScratchDir scratch;
  const std::string table = scratch / "sigma.csv";
  std::ofstream(table) << "distance_m,sigma_m\n0,0.05\n4,0.1\n12,0.5\n";
  RangingConfig c;
  c.enabled = true;
  c.sigma_m = 3.0;  // ignored: the table has the say
  c.sigma_table_file = table;
  RangingRadio r(c, 5);
  r.add_node(0);
  r.add_node(1);
  EXPECT_DOUBLE_EQ(r.noise_sigma_m(8.0), 0.3);
  EXPECT_DOUBLE_EQ(r.noise_sigma_m(30.0), 0.5);
  const int n = 20000;
  for (const double d : {2.0, 8.0}) {
    const double sigma = r.noise_sigma_m(d);
    EXPECT_NEAR(range_errors(r, d, d, n).sigma, sigma, 0.03 * sigma) << d;
  }
}

TEST(RangingRadio, EachNodeDrawsItsOwnErrors) {
  RangingConfig c;
  c.enabled = true;
  c.scale_sigma = 0.02;
  c.bias_sigma_m = 0.2;
  RangingRadio a(c, 3), b(c, 3);
  a.add_node(1);
  a.add_node(2);
  b.add_node(2);  // the other order
  b.add_node(1);
  EXPECT_EQ(a.link_scale(1, 2), b.link_scale(1, 2));
  EXPECT_EQ(a.link_bias_m(1, 2), b.link_bias_m(2, 1));
  const RangingDeviceError e1 = ranging_device_error(c, 3, 1), e2 = ranging_device_error(c, 3, 2);
  EXPECT_NE(e1.scale, e2.scale);
  EXPECT_DOUBLE_EQ(a.link_scale(1, 2), 0.5 * (e1.scale + e2.scale));
  // No spread: no draw, every node nominal.
  EXPECT_EQ(ranging_device_error(RangingConfig{}, 3, 1).scale, 0.0);
}

struct Rig {
  explicit Rig(RadioConfig c) : streams(1), medium(sim, c, streams) {}
  kernel::Simulator sim;
  kernel::RandomStreams streams;
  Medium medium;
};

// One frame from node 1 at (0, 0) to node 2 at (d, 0); what node 2 receives.
std::optional<core::ports::ReceivedFrame> one_frame(RadioConfig c, double d) {
  c.channel.shadowing_sigma_db = 0;
  c.channel.fading_enabled = false;
  Rig rig(c);
  RadioNode& a = rig.medium.add_node(1, [] { return Point2D{0, 0}; });
  RadioNode& b = rig.medium.add_node(2, [d] { return Point2D{d, 0}; });
  std::optional<core::ports::ReceivedFrame> got;
  b.set_receive_handler([&](const core::ports::ReceivedFrame& f) { got = f; });
  core::ports::RadioFrame f;
  f.destination = 2;
  f.payload.assign(10, 1);
  a.send(f);
  rig.sim.run();
  return got;
}

TEST(RangingRadio, TheMediumReportsARangeOnlyWithARangingRadio) {
  const auto plain = one_frame({}, 10.0);
  ASSERT_TRUE(plain);
  EXPECT_FALSE(plain->range_m);
  RadioConfig c;
  c.ranging.enabled = true;
  c.ranging.sigma_m = 0.001;
  c.ranging.scale = 0.05;
  const auto ranged = one_frame(c, 10.0);
  ASSERT_TRUE(ranged && ranged->range_m);
  EXPECT_NEAR(*ranged->range_m, 10.5, 0.01);
  // The CC2420's power is what it was without the ranging radio.
  EXPECT_EQ(ranged->rssi_register, plain->rssi_register);
}

TEST(RangingRadio, DeviceGainSpreadShiftsALinkByItsEnds) {
  RadioConfig c;
  c.channel.device_gain_sigma_db = 3.0;
  const double g = device_gain_db(c.channel, 1, 1) + device_gain_db(c.channel, 1, 2);
  ASSERT_GT(std::abs(g), 0.5);  // this seed's two parts differ enough to see in 1 dB register steps
  const auto plain = one_frame({}, 5.0), spread = one_frame(c, 5.0);
  ASSERT_TRUE(plain && spread);
  EXPECT_NEAR(spread->rssi_register - plain->rssi_register, g, 1.0);  // both rounded to 1 dB steps
}

}  // namespace
}  // namespace smartobj::sim::radio
