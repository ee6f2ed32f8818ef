// The replay log's meta rows carry the filter's configuration: what add_slam_meta writes,
// slam_config_from_meta reads back, and a malformed value names its key.
#include "sim/cosim/slam_records.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace smartobj::sim::cosim {
namespace {

// A log whose only meta row is `key` = each of `bads` is refused, and the error names the key.
void expect_rejected(const std::string& key, std::initializer_list<const char*> bads) {
  for (const std::string bad : bads) {
    core::slam::ReplayLog log;
    log.meta.emplace_back(key, bad);
    std::uint64_t seed = 0;
    try {
      (void)slam_config_from_meta(log, seed);
      ADD_FAILURE() << key << ": accepted '" << bad << "'";
    } catch (const core::slam::ReplayLogError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST(SlamRecords, OdometryBiasPriorRoundTripsThroughTheMetaRows) {
  core::slam::RangeOnlySlamConfig config;
  config.odometry_bias = {0.006, 0.0125};
  config.shadowing_decorrelation_m = 1.0;
  core::slam::ReplayLog log;
  add_slam_meta(log, config, 42);
  std::uint64_t seed = 0;
  const core::slam::RangeOnlySlamConfig back = slam_config_from_meta(log, seed);
  EXPECT_EQ(seed, 42u);
  EXPECT_EQ(back.odometry_bias.curvature_sigma_rad_per_m, 0.006);
  EXPECT_EQ(back.odometry_bias.turn_scale_sigma, 0.0125);
  EXPECT_EQ(back.shadowing_decorrelation_m, 1.0);
}

TEST(SlamRecords, NoBiasStatesWriteNoBiasRowsAndReadBackAsNone) {
  core::slam::ReplayLog log;
  add_slam_meta(log, core::slam::RangeOnlySlamConfig{}, 1);
  EXPECT_EQ(log.find_meta("curvature_bias_sigma_rad_per_m"), nullptr);
  EXPECT_EQ(log.find_meta("turn_scale_bias_sigma"), nullptr);
  std::uint64_t seed = 0;
  EXPECT_FALSE(slam_config_from_meta(log, seed).odometry_bias.any());
}

TEST(SlamRecords, AMalformedBiasSigmaNamesItsKey) {
  for (const std::string key : {"curvature_bias_sigma_rad_per_m", "turn_scale_bias_sigma"})
    expect_rejected(key, {"-0.01", "0", "nan", "inf", "lots"});
}

TEST(SlamRecords, TrackedShadowingRoundTripsWithItsNoise) {
  core::slam::RangeOnlySlamConfig config;
  config.track_shadowing = true;
  config.independent_noise_db = 1.75;
  core::slam::ReplayLog log;
  add_slam_meta(log, config, 3);
  std::uint64_t seed = 0;
  const core::slam::RangeOnlySlamConfig back = slam_config_from_meta(log, seed);
  EXPECT_TRUE(back.track_shadowing);
  EXPECT_EQ(back.independent_noise_db, 1.75);

  core::slam::ReplayLog untracked;
  add_slam_meta(untracked, core::slam::RangeOnlySlamConfig{}, 3);
  EXPECT_EQ(untracked.find_meta("track_shadowing"), nullptr);
  EXPECT_FALSE(slam_config_from_meta(untracked, seed).track_shadowing);

  expect_rejected("track_shadowing", {"0", "0.05", "31", "-2", "nan", "inf", "yes"});
}

// The rival-place test's margin replays as run, 0 (off) included; a log without it replays with the default.
TEST(SlamRecords, RivalMarginRoundTripsAndAMalformedOneNamesItsKey) {
  for (const double margin : {0.0, 4.5}) {
    core::slam::RangeOnlySlamConfig config;
    config.rival_margin = margin;
    core::slam::ReplayLog log;
    add_slam_meta(log, config, 5);
    std::uint64_t seed = 0;
    EXPECT_EQ(slam_config_from_meta(log, seed).rival_margin, margin);
  }
  std::uint64_t seed = 0;
  EXPECT_EQ(slam_config_from_meta(core::slam::ReplayLog{}, seed).rival_margin,
            core::slam::RangeOnlySlamConfig{}.rival_margin);
  expect_rejected("rival_margin", {"-1", "nan", "inf", "high"});
}

}  // namespace
}  // namespace smartobj::sim::cosim
