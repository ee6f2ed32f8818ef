// Each fault does to a run what it says, as the run's own outputs show: short runs of the small mission (or its
// first seconds) with one fault, against the same seed without it where the effect is a difference.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/cosim/co_simulation.hpp"
#include "sim/output/run_record.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/support/slurp.hpp"

namespace smartobj::sim::faults {
namespace {

using json = nlohmann::json;

struct Outcome {
  json metrics;
  std::vector<json> events;
  core::io::Trajectory truth, odometry;
  std::vector<json> of_type(const std::string& type) const {
    std::vector<json> out;
    for (const auto& e : events)
      if (e["type"] == type) out.push_back(e);
    return out;
  }
};

// The small mission with `faults` (a YAML list, or "" for none), run for `duration_s` with every event logged.
Outcome run(const std::string& faults, double duration_s, const test::ScratchDir& dir, const std::string& tag) {
  std::string yaml = "base: scenarios/mission_small.yaml\nrun: {outputs: {events: all, map_png: false}}\n";
  if (!faults.empty()) yaml += "faults:\n" + faults;
  const scenario::Scenario s = scenario::load_scenario_from_string(yaml, "fault_test.yaml");
  cosim::CoSimulation cosim(s, {1, duration_s, "smartobj test"});
  output::RunRecord record = cosim.run();
  Outcome o{record.metrics, {}, record.truth, record.odometry};
  const std::string out = dir / tag;
  output::write_run(record, out);
  std::ifstream in(out + "/events.jsonl");
  for (std::string line; std::getline(in, line);) o.events.push_back(json::parse(line));
  o.metrics = json::parse(test::slurp(out + "/metrics.json"));
  return o;
}

double mean_rssi(const Outcome& o, int mote, double from_s, double to_s) {
  double sum = 0;
  int n = 0;
  for (const auto& e : o.of_type("range_observation"))
    if (e["mote"] == mote && e["t"].get<double>() >= from_s && e["t"].get<double>() < to_s) {
      sum += e["rssi_dbm"].get<double>();
      ++n;
    }
  return n ? sum / n : NAN;
}

int observations(const Outcome& o, int mote, double from_s, double to_s) {
  int n = 0;
  for (const auto& e : o.of_type("range_observation"))
    if ((mote == 0 || e["mote"] == mote) && e["t"].get<double>() >= from_s && e["t"].get<double>() < to_s) ++n;
  return n;
}

TEST(FaultRuns, ADeadMoteIsSilentUntilItRebootsAndIsDiscoveredThen) {
  test::ScratchDir dir;
  const Outcome o = run("  - {kind: mote_off, at_s: 0, until_s: 12, mote: cereal_box}\n", 20, dir, "off");
  ASSERT_EQ(o.of_type("fault_start").size(), 1u);
  ASSERT_EQ(o.of_type("fault_end").size(), 1u);
  EXPECT_EQ(o.of_type("fault_start")[0]["mote"], 1);
  EXPECT_DOUBLE_EQ(o.of_type("fault_end")[0]["t"].get<double>(), 12.0);
  EXPECT_EQ(observations(o, 1, 0, 12), 0);
  EXPECT_GT(observations(o, 1, 12, 20), 0);
  EXPECT_GT(observations(o, 2, 0, 12), 0);  // the other mote was heard all along
  for (const auto& d : o.of_type("mote_discovered"))
    if (d["mote"] == 1) {
      EXPECT_GE(d["t"].get<double>(), 12.0);
    }
  EXPECT_EQ(o.metrics["faults"]["by_kind"]["mote_off"]["began"], 1);
  EXPECT_EQ(o.metrics["faults"]["by_kind"]["mote_off"]["ended"], 1);
}

// The mean power at the robot of the mote's frames, received or lost (no survivor bias near the sensitivity).
double mean_power_from(const Outcome& o, int mote, double from_s, double to_s) {
  double sum = 0;
  int n = 0;
  for (const auto& e : o.events)
    if ((e["type"] == "radio_rx" || e["type"] == "radio_loss") && e["src"] == mote && e["rx"] != 1 &&
        e["t"].get<double>() >= from_s && e["t"].get<double>() < to_s) {
      sum += e["power_dbm"].get<double>();
      ++n;
    }
  return n ? sum / n : NAN;
}

TEST(FaultRuns, ATxPowerDropLowersTheMotesPowerAtTheRobotByTheDrop) {
  test::ScratchDir dir;
  const Outcome base = run("", 12, dir, "base");
  const Outcome weak = run("  - {kind: tx_power, at_s: 5, until_s: 10, mote: shoe_box, tx_power_dbm: -15}\n", 12, dir, "weak");
  EXPECT_NEAR(mean_rssi(base, 2, 0, 5), mean_rssi(weak, 2, 0, 5), 1e-9);  // the same run until the fault
  for (const auto& e : weak.of_type("radio_tx"))
    if (e["src"] == 2) {
      const double t = e["t"].get<double>();
      EXPECT_EQ(e["tx_dbm"].get<double>(), t >= 5 && t < 10 ? -15.0 : 0.0) << "at " << t;
    }
  // 15 dB less; the robot's path drifts apart from the base run's after the fault, so not exactly.
  EXPECT_NEAR(mean_power_from(base, 2, 5, 10) - mean_power_from(weak, 2, 5, 10), 15.0, 3.0);
  EXPECT_EQ(weak.metrics["faults"]["schedule"][0]["began_s"], 5.0);
  EXPECT_EQ(base.metrics.count("faults"), 0u);
}

TEST(FaultRuns, AnInterferenceBurstLosesItsRateOfFramesInsideItsAreaAndIsDeterministic) {
  test::ScratchDir dir;
  const std::string burst = "  - {kind: interference, at_s: 5, until_s: 12, loss_rate: 1.0}\n";
  const Outcome o = run(burst, 16, dir, "burst");
  EXPECT_EQ(observations(o, 0, 5, 12), 0);
  EXPECT_GT(observations(o, 0, 0, 5), 0);
  EXPECT_GT(observations(o, 0, 12, 16), 0);
  const auto lost = o.metrics["radio"]["lost"]["interference"].get<int>();
  EXPECT_GT(lost, 0);
  EXPECT_EQ(o.metrics["faults"]["schedule"][0]["frames_lost"], lost);
  EXPECT_EQ(o.of_type("fault_end").at(0)["frames_lost"], lost);
  // Half the rate, inside an area holding one mote only (shoe_box at (0.8, 3.9)): only frames to it are lost.
  const Outcome half = run("  - {kind: interference, at_s: 0, loss_rate: 0.5, area: {min: [0.2, 3.2], max: [1.4, 4.6]}}\n",
                           30, dir, "half");
  int to_mote = 0, taken = 0;
  for (const auto& e : half.of_type("radio_loss"))
    if (e["reason"] == "interference") {
      ++taken;
      EXPECT_EQ(e["rx"], 2);
    }
  for (const auto& e : half.of_type("radio_rx")) to_mote += e["rx"] == 2 ? 1 : 0;
  ASSERT_GT(taken + to_mote, 25);
  EXPECT_NEAR(static_cast<double>(taken) / (taken + to_mote), 0.5, 0.25);
  EXPECT_EQ(run(burst, 16, dir, "again").metrics.dump(), o.metrics.dump());
}

// A fault inserted before another leaves the other's random draws as they were: the burst alone and the burst
// behind a second one that loses nothing (rate 0, its own stream) lose the same frames.
TEST(FaultRuns, AFaultInsertedBeforeAnotherLeavesItsDrawsUnchanged) {
  test::ScratchDir dir;
  const std::string burst = "  - {kind: interference, at_s: 0, loss_rate: 0.5}\n";
  const auto losses = [](const Outcome& o) {
    std::vector<std::string> out;
    for (const auto& e : o.of_type("radio_loss"))
      if (e["reason"] == "interference") out.push_back(e.dump());
    return out;
  };
  const auto alone = losses(run(burst, 6, dir, "alone"));
  ASSERT_GT(alone.size(), 5u);
  EXPECT_EQ(losses(run("  - {kind: interference, at_s: 0, loss_rate: 0}\n" + burst, 6, dir, "behind")), alone);
}

TEST(FaultRuns, AKidnappedRobotIsMovedWithoutItsOdometryNoticingAndItsEstimateIsThrownOff) {
  test::ScratchDir dir;
  const Outcome o = run("  - {kind: kidnap, at_s: 8, to: {x: 4.8, y: 1.2, theta_deg: 180}}\n", 14, dir, "kidnap");
  const auto at = [](const core::io::Trajectory& t, double s) {
    for (const auto& p : t)
      if (p.time.seconds() >= s) return p;
    return t.back();
  };
  const auto before = at(o.truth, 7.9), after = at(o.truth, 8.1);
  EXPECT_NEAR(after.pose.x, 4.8, 0.1);
  EXPECT_NEAR(after.pose.y, 1.2, 0.1);
  const double odo_step = std::hypot(at(o.odometry, 8.1).pose.x - at(o.odometry, 7.9).pose.x,
                                     at(o.odometry, 8.1).pose.y - at(o.odometry, 7.9).pose.y);
  EXPECT_LT(odo_step, 0.2);
  EXPECT_GT(std::hypot(after.pose.x - before.pose.x, after.pose.y - before.pose.y), 1.0);
  const auto& f = o.metrics["faults"]["schedule"][0];
  EXPECT_TRUE(f["pose_thrown_off"].get<bool>());
  EXPECT_GT(f["pose_error_peak_m"].get<double>(), 1.0);
  EXPECT_EQ(o.of_type("fault_start").at(0)["to"], json::array({4.8, 1.2}));
}

TEST(FaultRuns, OnASlipperyFloorTheOdometryCountsMoreThanTheRobotMoves) {
  test::ScratchDir dir;
  const Outcome base = run("", 20, dir, "base");
  const Outcome slip = run("  - {kind: slippery_floor, at_s: 0, slip: 0.5, area: {min: [0, 0], max: [6, 5]}}\n", 20, dir, "slip");
  EXPECT_LT(slip.metrics["distance_m"].get<double>(), base.metrics["distance_m"].get<double>());
  EXPECT_GT(slip.metrics["odometry_final_error_m"].get<double>(), 3 * base.metrics["odometry_final_error_m"].get<double>() + 0.2);
}

TEST(FaultRuns, ABlockedPassageStopsTheRobotWhereItStandsAndNothingElseKnowsOfIt) {
  test::ScratchDir dir;
  // Across the route's first leg, (1, 1) to (3, 1.2), from 2 s to 10 s.
  const Outcome o = run("  - {kind: blocked_passage, at_s: 2, until_s: 10, area: {min: [2.0, 0.2], max: [2.3, 2.0]}}\n",
                        14, dir, "blocked");
  EXPECT_GT(o.metrics["collisions"].get<int>(), 0);
  // The body's half length is 0.22 m: its centre stays that far before the box.
  for (const auto& p : o.truth)
    if (p.time.seconds() >= 2.0 && p.time.seconds() < 10.0) {
      EXPECT_LT(p.pose.x, 2.0 - 0.15) << "at " << p.time.seconds();
    }
  EXPECT_EQ(o.metrics["faults"]["by_kind"]["blocked_passage"]["ended"], 1);
}

TEST(FaultRuns, AMoteWhoseBatteryIsSpentStopsForGood) {
  test::ScratchDir dir;
  const Outcome o = run("  - {kind: battery, at_s: 0, mote: cereal_box, capacity_j: 0.3}\n", 20, dir, "battery");
  const auto starts = o.of_type("fault_start");
  ASSERT_EQ(starts.size(), 1u);
  const double empty_at = starts[0]["t"].get<double>();
  EXPECT_GE(starts[0]["spent_j"].get<double>(), 0.3);
  EXPECT_GT(empty_at, 1.0);
  EXPECT_LT(empty_at, 19.0);
  EXPECT_GT(observations(o, 1, 0, empty_at), 0);
  EXPECT_EQ(observations(o, 1, empty_at + 0.01, 20), 0);
  EXPECT_EQ(o.metrics["faults"]["schedule"][0]["began_s"], empty_at);
}

// The cereal box (mote 1) carried across the room at 5 s: its mote is scored where it now stands, its range
// bound counts only what was heard from there, and no path-unknown bound is given for two places.
TEST(FaultRuns, AMovedObjectsMoteIsScoredWhereItNowStands) {
  test::ScratchDir dir;
  const Outcome o = run("  - {kind: object_moved, at_s: 5, object: cereal_box, to: {x: 1.5, y: 4.2}}\n", 30, dir, "moved");
  const Outcome still = run("", 30, dir, "still");
  const auto mote = [](const Outcome& r, int id) {
    for (const auto& m : r.metrics["motes"])
      if (m["id"] == id) return m;
    ADD_FAILURE() << "mote " << id << " not scored";
    return json();
  };
  const json moved = mote(o, 1), other = mote(o, 2);
  EXPECT_EQ(moved["true_xy"], json::array({1.5, 4.2}));
  EXPECT_TRUE(moved["crlb_slam_m"].is_null());
  EXPECT_FALSE(other["crlb_slam_m"].is_null()) << "the mote not moved keeps its bound";
  EXPECT_EQ(mote(still, 1)["true_xy"], json::array({5.4, 1.0}));
  EXPECT_FALSE(mote(still, 1)["crlb_slam_m"].is_null());
}

}  // namespace
}  // namespace smartobj::sim::faults
