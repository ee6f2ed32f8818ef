#include "sim/cosim/co_simulation.hpp"

#include <gtest/gtest.h>

#include "tests/support/slurp.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <fstream>
#include <sstream>

#include "sim/scenario/load_scenario.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::cosim {
namespace {

namespace fs = std::filesystem;

using smartobj::test::slurp;

fs::path run_office(std::uint64_t seed, const std::string& tag) {
  const scenario::Scenario s = scenario::load_scenario("scenarios/office.yaml");
  CoSimulation cosim(s, {seed, 30.0, "smartobj test"});
  const output::RunRecord record = cosim.run();
  const fs::path out = smartobj::test::temp_path("smartobj-cosim-test-" + tag);
  output::write_run(record, out.string());
  return out;
}

TEST(CoSimulation, SameSeedGivesByteIdenticalFilesAndAnotherSeedChangesOdometry) {
  const fs::path a = run_office(7, "a"), b = run_office(7, "b"), c = run_office(8, "c");
  for (const char* name : {"scenario.yaml", "truth.tum", "odometry.tum", "events.jsonl", "metrics.json", "map.png"}) {
    ASSERT_TRUE(fs::exists(a / name)) << name;
    EXPECT_EQ(slurp(a / name), slurp(b / name)) << name << " differs between identical runs";
  }
  EXPECT_TRUE(fs::exists(a / "timing.json"));
  EXPECT_NE(slurp(a / "odometry.tum"), slurp(c / "odometry.tum"));
  for (const auto& p : {a, b, c}) fs::remove_all(p);
}

TEST(CoSimulation, MetricsDescribeTheRun) {
  const scenario::Scenario s = scenario::load_scenario("scenarios/office.yaml");
  CoSimulation cosim(s, {3, 20.0, "smartobj test"});
  const output::RunRecord r = cosim.run();
  EXPECT_DOUBLE_EQ(r.metrics.at("sim_time_s").get<double>(), 20.0);
  // 20 s at a 0.4 m/s cruise, minus turns and the ramp-up: several metres, never more than 8.
  EXPECT_GT(r.metrics.at("distance_m").get<double>(), 3.0);
  EXPECT_LT(r.metrics.at("distance_m").get<double>(), 8.0);
  EXPECT_GE(r.metrics.at("odometry_final_error_m").get<double>(), 0.0);
  EXPECT_EQ(r.truth.size(), r.odometry.size());
  EXPECT_EQ(r.truth.size(), 202u);  // 10 Hz for 20 s, plus the samples at 0 and at the end
}

TEST(CoSimulation, CostBreakdownAddsUpToTheWallTimeAndCountsTheWork) {
  const scenario::Scenario s = scenario::load_scenario("scenarios/office.yaml");
  CoSimulation cosim(s, {3, 20.0, "smartobj test"});
  const output::RunRecord r = cosim.run();
  double wall = 0.0, cpu = 0.0;
  std::map<std::string, double> by_name;
  for (const auto& c : r.costs.components) {
    wall += c.wall_s;
    cpu += c.cpu_s;
    by_name[c.name] = c.wall_s;
  }
  EXPECT_NEAR(wall, r.wall_time_s, 1e-9 + 1e-9 * r.wall_time_s);
  EXPECT_NEAR(cpu, r.costs.cpu_time_s, 1e-9 + 1e-9 * r.costs.cpu_time_s);
  // 20 s of the office mission: the robot drives (physics), listens (radio) and maps (SLAM).
  for (const char* name : {"physics", "radio", "slam", "mission_logic", "output", "other"}) EXPECT_GT(by_name.at(name), 0.0) << name;
  std::map<std::string, std::uint64_t> counts(r.costs.counts.begin(), r.costs.counts.end());
  EXPECT_GE(counts.at("events_dispatched"), 2000u + 1000u);  // 100 Hz physics and 50 Hz odometry for 20 s
  EXPECT_GT(counts.at("packets_sent"), 0u);
  EXPECT_GT(counts.at("packets_received"), 0u);
  EXPECT_GE(counts.at("subframes_rendered"), counts.at("frames_rendered"));
  EXPECT_GE(counts.at("frames_rendered"), counts.at("frames_described"));
  EXPECT_EQ(by_name.at("rendering") > 0.0, counts.at("frames_rendered") > 0);
}

TEST(CoSimulation, OptionsOverrideSeedAndDuration) {
  const scenario::Scenario s = scenario::load_scenario("scenarios/office.yaml");
  const scenario::Scenario r = resolve(s, {99, 5.0, ""});
  EXPECT_EQ(r.run.seed, 99u);
  EXPECT_DOUBLE_EQ(r.run.duration_s, 5.0);
  EXPECT_EQ(resolve(s, {}).run.seed, s.run.seed);
}

}  // namespace
}  // namespace smartobj::sim::cosim

namespace smartobj::sim::cosim {
namespace {

// The radio stack's acceptance, on the office: every mote answers HELLO, its packets become range observations,
// and losses are logged with their reason.
TEST(CoSimulation, OfficeRunDiscoversEveryMoteAndLogsRangesAndLossesWithReasons) {
  scenario::Scenario s = scenario::load_scenario("scenarios/office.yaml");
  s.run.outputs.events = scenario::EventSelection::all();
  CoSimulation cosim(s, {1, 60.0, "smartobj test"});
  const output::RunRecord r = cosim.run();
  EXPECT_EQ(r.metrics.at("discovery").at("motes_discovered").get<int>(), 8);
  ASSERT_TRUE(r.events.has_file());
  const std::filesystem::path events = smartobj::test::temp_path("smartobj-cosim-events.jsonl");
  r.events.copy_to(events);
  const std::string log = smartobj::test::slurp(events);
  std::size_t discovered = 0, ranges = 0, losses_with_reason = 0;
  for (std::size_t at = 0; (at = log.find("\"type\":\"mote_discovered\"", at)) != std::string::npos; ++at) ++discovered;
  for (std::size_t at = 0; (at = log.find("\"type\":\"range_observation\"", at)) != std::string::npos; ++at) ++ranges;
  for (std::size_t at = 0; (at = log.find("\"type\":\"radio_loss\"", at)) != std::string::npos; ++at)
    losses_with_reason += log.compare(log.find("\"reason\":\"", at), 10, "\"reason\":\"") == 0;
  EXPECT_EQ(discovered, 8u);
  EXPECT_GT(ranges, 8u * 30u);  // a HELLO per second for 60 s, answered by every mote in range
  EXPECT_GT(losses_with_reason, 0u) << "eight motes replying to one HELLO must collide now and then";
  const auto& radio = r.metrics.at("radio");
  EXPECT_EQ(radio.at("lost_total").get<std::uint64_t>(), [&] {
    std::uint64_t sum = 0;
    for (const auto& [reason, n] : radio.at("lost").items()) sum += n.get<std::uint64_t>();
    return sum;
  }());
  EXPECT_EQ(r.metrics.at("motes").size(), 8u);
}

}  // namespace
}  // namespace smartobj::sim::cosim
