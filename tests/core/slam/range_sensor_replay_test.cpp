// A replay log of a range sensor (core/slam/REPLAY_FORMAT.md): the sensor is chosen by its meta key, a bad
// kind or a table sensor without its table is refused with the line, range rows are read as ranges by a
// range sensor and as eq. (1)'s dBm by the rssi one, and rssi rows given to a range sensor are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/slam/replay_meta.hpp"
#include "core/slam/replay_run.hpp"

namespace smartobj::core::slam {
namespace {

std::string meta_error(const std::string& text) {
  RangeOnlySlamConfig c;
  try {
    (void)apply_replay_meta(read_replay_log_text(text, "log.csv"), c);
  } catch (const ReplayLogError& e) {
    return e.what();
  }
  return "";
}

TEST(RangeSensorReplay, TheMetaKeyChoosesTheSensor) {
  RangeOnlySlamConfig c;
  (void)apply_replay_meta(read_replay_log_text("smartobj-replay,2\nmeta,sensor.kind,gaussian_range\n"
                                               "meta,sensor.sigma_m,0.3\nmeta,self_calibration.range_scale_sigma,0.02\n",
                                               "log.csv"),
                          c);
  EXPECT_EQ(c.sensor.kind, ranging::RangeSensorKind::kGaussianRange);
  EXPECT_EQ(c.sensor.sigma_m, 0.3);
  EXPECT_EQ(c.self_calibration.range_scale_sigma, 0.02);
}

TEST(RangeSensorReplay, BadValuesAreRefusedWithTheirLine) {
  const std::string kind = meta_error("smartobj-replay,2\nmeta,sensor.kind,uwb\n");
  EXPECT_NE(kind.find("log.csv:2: meta sensor.kind"), std::string::npos) << kind;
  EXPECT_NE(kind.find("gaussian_range"), std::string::npos) << kind;  // says what is expected
  const std::string sigma = meta_error("smartobj-replay,2\nmeta,sensor.sigma_m,-1\n");
  EXPECT_NE(sigma.find("log.csv:2: meta sensor.sigma_m"), std::string::npos) << sigma;
  const std::string scale = meta_error("smartobj-replay,2\nmeta,self_calibration.range_scale_sigma,0.9\n");
  EXPECT_NE(scale.find("log.csv:2: meta self_calibration.range_scale_sigma"), std::string::npos) << scale;
  const std::string spelled = meta_error("smartobj-replay,2\nmeta,sensor.knd,table\n");
  EXPECT_NE(spelled.find("did you mean 'sensor.kind'"), std::string::npos) << spelled;
  const std::string table = meta_error("smartobj-replay,2\n# a table sensor without its table\nmeta,sensor.kind,table\n");
  EXPECT_NE(table.find("log.csv:3: meta sensor.kind"), std::string::npos) << table;
  EXPECT_NE(table.find("calibration"), std::string::npos) << table;
  EXPECT_EQ(meta_error("smartobj-replay,2\nmeta,sensor.kind,table\nmeta,calibration,0:0.1;50:0.5\n"), "");
}

// A robot standing still at the origin 10 m from one mote: what the filter's first particle cloud is
// seeded from tells which reading it took.
ReplayLog one_range_log(const std::string& rows) {
  return read_replay_log_text("smartobj-replay,2\nmeta,bounds_m,-20,-20,20,20\nmeta,start_pose,0,0,0\n" + rows,
                              "log.csv");
}

TEST(RangeSensorReplay, RangeRowsAreRangesToARangeSensor) {
  RangeOnlySlamConfig c;
  ReplayLog log = one_range_log("range,0,7,10\n");
  (void)apply_replay_meta(log, c);
  c.sensor.kind = ranging::RangeSensorKind::kGaussianRange;
  c.sensor.sigma_m = 0.05;
  const ReplayResult r = run_replay(log, c, 1);
  ASSERT_EQ(r.motes.size(), 1u);
  EXPECT_EQ(r.motes[0].observations, 1);
  // The rssi filter sees the same row as eq. (1)'s dBm: one packet heard too.
  RangeOnlySlamConfig rssi;
  (void)apply_replay_meta(log, rssi);
  EXPECT_EQ(run_replay(log, rssi, 1).motes.size(), 1u);
}

TEST(RangeSensorReplay, RssiRowsAreRefusedByARangeSensor) {
  RangeOnlySlamConfig c;
  const ReplayLog log = one_range_log("rssi,5,7,-60\n");
  (void)apply_replay_meta(log, c);
  c.sensor.kind = ranging::RangeSensorKind::kGaussianRange;
  try {
    (void)run_replay(log, c, 1);
    FAIL() << "rssi rows were accepted by a range sensor";
  } catch (const ReplayLogError& e) {
    EXPECT_NE(std::string(e.what()).find("rssi rows (the first at time_ns 5)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace smartobj::core::slam
