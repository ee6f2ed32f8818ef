// The replay log's meta rows carry the filter's configuration: every setting of its field list round-trips,
// an unknown or misspelled key is an error naming its line and the nearest key, a malformed value names its
// key, and version 1 logs are read with their old key names.
#include "core/slam/replay_meta.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "core/common/config_text.hpp"

namespace smartobj::core::slam {
namespace {

ReplayLog log_with(std::initializer_list<MetaRow> rows, int version = kReplayFormatVersion) {
  ReplayLog log;
  log.source = "test.csv";
  log.version = version;
  log.meta = rows;
  return log;
}

std::string error_of(const ReplayLog& log) {
  RangeOnlySlamConfig c;
  try {
    (void)apply_replay_meta(log, c);
  } catch (const ReplayLogError& e) {
    return e.what();
  }
  return "";
}

// Every listed setting, set away from its default, is written and read back exactly.
TEST(ReplayMeta, EverySettingRoundTripsThroughTheMetaRows) {
  RangeOnlySlamConfig config;
  config.init = InitMethod::kTrilateration;
  config.domain = MeasurementDomain::kRange;
  config.sigma_db = 5.5;
  config.particle_filter.particles = 777;
  config.particle_filter.ambiguity_margin = 0.0;
  config.reinitialisation.enabled = false;
  config.odometry_bias = {0.006, 0.0125};
  config.track_shadowing = true;
  config.independent_noise_db = 1.75;
  config.pending_from_grid = false;
  config.motion.theta_var_per_m = 3e-4;
  config.path_loss.n_p = 2.3;
  config.bounds = {-1, -2, 30, 40};
  config.initial_pose = {1.5, 2.5, 0.25};
  config.path_loss.rssi_offset_dbm = -44;
  ReplayLog log;
  log.source = "mem";
  write_slam_meta(log, config, 42);
  RangeOnlySlamConfig back;
  EXPECT_EQ(apply_replay_meta(log, back), std::optional<std::uint64_t>(42));
  config::for_each_field(config, [&](const std::string& key, const auto& member, const config::Field&, const char*) {
    std::string read;
    config::for_each_field(back, [&](const std::string& k, const auto& m, const config::Field&, const char*) {
      if (k == key) read = config::to_text(m);
    });
    EXPECT_EQ(read, config::to_text(member)) << key;
  });
  EXPECT_EQ(back.bounds.max_y, 40);
  EXPECT_EQ(back.initial_pose.theta, 0.25);
  EXPECT_EQ(back.path_loss.rssi_offset_dbm, -44);
}

TEST(ReplayMeta, AMisspelledKeyIsAnErrorNamingItsLineAndTheNearestKey) {
  const std::string e = error_of(log_with({{"source", "x", 2}, {"sigma_dB", "4", 3}}));
  EXPECT_NE(e.find("test.csv:3: meta sigma_dB: unknown key (did you mean 'sigma_db'?)"), std::string::npos) << e;
  const std::string nested = error_of(log_with({{"particle_filter.particle", "500", 7}}));
  EXPECT_NE(nested.find("test.csv:7:"), std::string::npos) << nested;
  EXPECT_NE(nested.find("did you mean 'particle_filter.particles'"), std::string::npos) << nested;
  EXPECT_NE(error_of(log_with({{"colour", "red", 4}})).find("test.csv:4: meta colour: unknown key"), std::string::npos);
  // A setting named without its section.
  EXPECT_NE(error_of(log_with({{"particles", "500", 6}})).find("did you mean 'particle_filter.particles'"), std::string::npos);
}

TEST(ReplayMeta, AMalformedValueNamesItsKeyAndWhatWasExpected) {
  for (const auto& [key, bad] : std::initializer_list<std::pair<const char*, const char*>>{
           {"sigma_db", "-1"}, {"sigma_db", "nan"}, {"particle_filter.particles", "12.5"},
           {"particle_filter.particles", "-5"}, {"reinitialisation.enabled", "yes"}, {"init", "pf2"},
           {"rival_margin", "inf"}, {"odometry_bias.curvature_sigma_rad_per_m", "-0.01"},
           {"bounds_m", "0,0,-1,5"}, {"start_pose", "nan,0,0"}, {"seed", "-1"}, {"walls", "0:0:1"}}) {
    const std::string e = error_of(log_with({{key, bad, 9}}));
    EXPECT_NE(e.find(std::string("test.csv:9: meta ") + key + ": "), std::string::npos) << key << "=" << bad << ": " << e;
  }
}

TEST(ReplayMeta, ABoxBeyondTheLargestSupportedCoordinateIsRefused) {
  const std::string e = error_of(log_with({{"bounds_m", "-1e300,-1e300,1e300,1e300", 4}}));
  EXPECT_NE(e.find("test.csv:4: meta bounds_m: a coordinate of -1e+300 m is beyond the largest supported, 1e+06 m"),
            std::string::npos) << e;
  EXPECT_EQ(error_of(log_with({{"bounds_m", "-5e5,-10,5e5,10", 4}})), "");
}

TEST(ReplayMeta, AKeyGivenTwiceIsAnError) {
  const std::string e = error_of(log_with({{"sigma_db", "4", 2}, {"sigma_db", "6", 5}}));
  EXPECT_NE(e.find("test.csv:5: meta sigma_db: duplicate key"), std::string::npos) << e;
}

TEST(ReplayMeta, DescriptiveKeysAreCarriedAlong) {
  EXPECT_EQ(error_of(log_with({{"source", "a robot", 2}, {"scenario", "hall", 3}, {"description", "d", 4}, {"note", "n", 5}})),
            "");
}

// A version 1 log (the keys of its time) replays with the same settings.
TEST(ReplayMeta, AVersionOneLogIsReadWithItsOldKeyNames) {
  const ReplayLog log = log_with({{"init", "pf"}, {"particles", "600"}, {"ambiguity_margin", "2"}, {"reinitialise", "0"},
                                  {"track_shadowing", "1.5"}, {"curvature_bias_sigma_rad_per_m", "0.004"},
                                  {"turn_scale_bias_sigma", "0.01"}, {"pending_from_grid", "1"}},
                                 1);
  RangeOnlySlamConfig c;
  (void)apply_replay_meta(log, c);
  EXPECT_EQ(c.init, InitMethod::kParticleFilter);
  EXPECT_EQ(c.particle_filter.particles, 600);
  EXPECT_EQ(c.particle_filter.ambiguity_margin, 2.0);
  EXPECT_FALSE(c.reinitialisation.enabled);
  EXPECT_TRUE(c.track_shadowing);
  EXPECT_EQ(c.independent_noise_db, 1.5);
  EXPECT_EQ(c.odometry_bias.curvature_sigma_rad_per_m, 0.004);
  EXPECT_EQ(c.odometry_bias.turn_scale_sigma, 0.01);
  EXPECT_TRUE(c.pending_from_grid);
  // In a version 2 log the old names are unknown keys; in a version 1 log any other key is a note.
  EXPECT_NE(error_of(log_with({{"particles", "600", 3}})).find("unknown key"), std::string::npos);
  EXPECT_EQ(error_of(log_with({{"operator", "jane", 3}}, 1)), "");
}

TEST(ReplayMeta, WithoutAStartPoseTheFirstTruePoseIsTheMapOrigin) {
  ReplayLog log = log_with({});
  log.truth_poses.push_back({common::Time::zero(), {3, 4, 0.5}});
  RangeOnlySlamConfig c;
  (void)apply_replay_meta(log, c);
  EXPECT_EQ(c.initial_pose.x, 3);
  EXPECT_EQ(c.initial_pose.theta, 0.5);
}

}  // namespace
}  // namespace smartobj::core::slam
