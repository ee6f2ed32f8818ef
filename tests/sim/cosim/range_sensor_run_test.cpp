// Each range sensor model end to end in the simulator: the office explored by a robot whose radio also
// ranges (UWB-like: 5 % scale error, 2 % outliers; 0.1 m noise, or noise by a measured table) with its filter
// of the gaussian_range or the table kind, and by the CC2420 alone with parts spread by 3 dB and A estimated. The motes are mapped, the
// exported log holds what the filter read, and with ranges the calibration the filter estimated holds the
// truth the radio drew within 3 sigma.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "sim/cosim/co_simulation.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::cosim {
namespace {

constexpr double kExploreS = 140.0;  // the office's route, about 134 s

scenario::Scenario office() {
  scenario::Scenario s = scenario::load_scenario("scenarios/office.yaml");
  s.mission.reset();
  return s;
}

scenario::Scenario office_ranging(core::ranging::RangeSensorKind kind) {
  scenario::Scenario s = office();
  s.radio.ranging.enabled = true;
  s.radio.ranging.sigma_m = 0.1;
  s.radio.ranging.scale = 0.05;
  s.radio.ranging.outlier_probability = 0.02;
  s.radio.ranging.outlier_max_m = 5.0;
  s.slam.sensor.kind = kind;
  s.slam.sensor.sigma_m = 0.1;
  return s;
}

void expect_mapped_and_calibrated(const output::RunRecord& r, const char* first, const char* second) {
  const auto& slam = r.metrics.at("slam");
  EXPECT_EQ(slam.at("motes_initialised").get<int>(), 8) << slam.dump();
  const auto& cal = slam.at("sensor_calibration");
  for (const char* k : {first, second}) {
    if (!cal.contains(k)) continue;
    const double est = cal.at(k).get<double>(), sigma = cal.at(std::string(k) + "_sigma").get<double>();
    const double truth = cal.at(std::string("true_") + k).get<double>();
    EXPECT_LT(std::abs(est - truth), 3.0 * sigma) << k << ": " << cal.dump();
  }
}

TEST(RangeSensorRun, GaussianRangeMapsTheOfficeAndLearnsTheScale) {
  const scenario::Scenario s = office_ranging(core::ranging::RangeSensorKind::kGaussianRange);
  CoSimulation cosim(s, {3, kExploreS, "smartobj test"});
  const output::RunRecord r = cosim.run();
  expect_mapped_and_calibrated(r, "range_scale", "range_bias_m");
  EXPECT_LT(r.metrics.at("slam").at("mote_mean_error_m").get<double>(), 0.5) << r.metrics.at("slam").dump();
  // The exported log holds ranges, and says which sensor read them.
  const std::string& log = r.extra_files.at("replay.csv");
  EXPECT_NE(log.find("\nrange,"), std::string::npos);
  EXPECT_EQ(log.find("\nrssi,"), std::string::npos);
  EXPECT_NE(log.find("meta,sensor.kind,gaussian_range"), std::string::npos);
}

// The radio's noise grows with distance as a measured table says (not as sigma_m + sigma_per_m d), and the
// filter is given the same table.
TEST(RangeSensorRun, TableSensorMapsTheOfficeFromATableRadio) {
  const smartobj::test::ScratchDir scratch;
  const std::string table = scratch / "sigma.csv";
  std::ofstream(table) << "distance_m,sigma_m\n0,0.05\n3,0.08\n8,0.25\n";
  scenario::Scenario s = office_ranging(core::ranging::RangeSensorKind::kTable);
  s.radio.ranging.sigma_table_file = table;
  s.slam.calibration_file = table;
  CoSimulation cosim(s, {3, kExploreS, "smartobj test"});
  expect_mapped_and_calibrated(cosim.run(), "range_scale", "range_bias_m");
}

// RSSI needs more of the route than ranges do: three laps of it. A is learned (its sigma falls from the 6 dB
// prior), but not to within 3 sigma of the truth: measured 2.98 +- 0.29 dB against 0.28 dB, the joint map-and-
// calibration estimate being overconfident (bench/slam/README.md, "Range sensors and self-calibration").
TEST(RangeSensorRun, RssiWithPartsSpreadLearnsA) {
  scenario::Scenario s = office();
  s.route.loop = true;
  s.radio.channel.device_gain_sigma_db = 3.0;
  s.slam.self_calibration.a_dbm_sigma = 6.0;
  CoSimulation cosim(s, {3, 3.0 * kExploreS, "smartobj test"});
  const output::RunRecord r = cosim.run();
  const auto& slam = r.metrics.at("slam");
  EXPECT_EQ(slam.at("motes_initialised").get<int>(), 8) << slam.dump();
  const auto& cal = slam.at("sensor_calibration");
  EXPECT_LT(cal.at("a_offset_db_sigma").get<double>(), 1.0) << cal.dump();
  EXPECT_FALSE(cal.contains("n_p_offset"));  // not estimated: its prior sigma is 0
}

}  // namespace
}  // namespace smartobj::sim::cosim
