// The `faults:` list: every kind loads with the keys it takes; a wrong kind, a key of another kind, a name that is
// no object, a time outside the run, an area or a pose outside the building are errors at file:line:column that
// say what was expected; the resolved scenario writes the schedule back as it loaded.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "sim/scenario/load_scenario.hpp"
#include "sim/scenario/write_scenario.hpp"
#include "tests/support/load_error.hpp"

namespace smartobj::sim::scenario {
namespace {

using test::load_error;
using test::room_with;

// The test room with one smart object (a mote) and one dummy, a 100 s run and `faults`.
std::string room_faults(const std::string& faults) {
  return room_with(
      "objects:\n"
      "  - {name: lamp, mote_id: 3, pose: {x: 5, y: 4}, size_m: [0.2, 0.2], height_m: 0.3, texture: metal}\n"
      "  - {name: crate, pose: {x: 5, y: 1}, size_m: [0.3, 0.3], height_m: 0.3, texture: wood}\n"
      "run: {duration_s: 100}\n"
      "faults:\n" +
      faults);
}

TEST(FaultSchedule, EveryKindLoadsWithTheKeysItTakes) {
  const Scenario s = load_scenario_from_string(room_faults(
                                                   "  - {kind: mote_off, at_s: 10, until_s: 20, mote: lamp}\n"
                                                   "  - {kind: tx_power, at_s: 5, mote: lamp, tx_power_dbm: -25}\n"
                                                   "  - {kind: interference, at_s: 1, duration_s: 4, loss_rate: 0.5, area: {min: [0, 0], max: [2, 2]}}\n"
                                                   "  - {kind: camera_outage, at_s: 30, until_s: 40}\n"
                                                   "  - {kind: kidnap, at_s: 50, to: {x: 5, y: 2.5, theta_deg: 90}}\n"
                                                   "  - {kind: slippery_floor, at_s: 0, area: {min: [1, 1], max: [2, 3]}, slip: 0.4}\n"
                                                   "  - {kind: blocked_passage, at_s: 20, until_s: 60, area: {min: [3, 3.2], max: [3.5, 5]}}\n"
                                                   "  - {kind: object_moved, at_s: 70, object: crate, to: {x: 4.5, y: 1}}\n"
                                                   "  - {kind: battery, at_s: 25, mote: lamp, capacity_j: 2.5}\n"
                                                   "mission: {}\n"),  // a camera outage needs the mission's camera
                                               "test.yaml");
  ASSERT_EQ(s.faults.size(), 9u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kMoteOff);
  EXPECT_EQ(*s.faults[0].until_s, 20.0);
  EXPECT_FALSE(s.faults[1].until_s);  // lasts to the end
  EXPECT_DOUBLE_EQ(*s.faults[2].until_s, 5.0);
  EXPECT_DOUBLE_EQ(s.faults[2].area->max.x, 2.0);
  EXPECT_NEAR(s.faults[4].to.theta, 1.5707963267948966, 1e-12);
  EXPECT_EQ(s.faults[7].object, "crate");
  EXPECT_DOUBLE_EQ(s.faults[8].capacity_j, 2.5);

  // The resolved scenario holds the same schedule, and loads back as it.
  const std::string written = write_scenario_yaml(s, {"test", 1});
  const Scenario again = load_scenario_from_string(written, "resolved.yaml");
  ASSERT_EQ(again.faults.size(), s.faults.size());
  EXPECT_EQ(write_scenario_yaml(again, {"test", 1}), written);
}

// A fault's stream is named by the fault, not by its index: inserting one before it, or moving it, keeps its name;
// two identical faults get distinct streams by their order among themselves; a name given replaces the content.
TEST(FaultSchedule, StreamNamesDoNotDependOnAFaultsPlaceInTheList) {
  const std::string burst = "  - {kind: interference, at_s: 1, duration_s: 4, loss_rate: 0.5}\n";
  const std::string outage = "  - {kind: tx_power, at_s: 5, mote: lamp, tx_power_dbm: -25}\n";
  const auto names = [](const std::string& faults) {
    return fault_stream_names(load_scenario_from_string(room_faults(faults), "test.yaml").faults);
  };
  const auto alone = names(burst);
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_EQ(alone[0], "fault.interference.at_s=1.until_s=5.loss_rate=0.5");
  EXPECT_EQ(names(outage + burst).at(1), alone[0]);
  EXPECT_EQ(names(burst + outage).at(0), alone[0]);
  const auto twice = names(burst + outage + burst);
  EXPECT_EQ(twice[0], alone[0]);
  EXPECT_EQ(twice[2], alone[0] + "#2");
  EXPECT_NE(names("  - {kind: interference, at_s: 1, duration_s: 4, loss_rate: 0.25}\n")[0], alone[0]);
  EXPECT_EQ(names("  - {kind: interference, name: microwave, at_s: 1, loss_rate: 0.5}\n")[0], "fault.named.microwave");
}

TEST(FaultSchedule, ANameIsUniqueAndNotEmptyAndWrittenBack) {
  EXPECT_EQ(load_error(room_faults("  - {kind: camera_outage, name: a, at_s: 10, until_s: 20}\n"
                                   "  - {kind: camera_outage, name: a, at_s: 30, until_s: 40}\nmission: {}\n")),
            "test.yaml:13:27: error: faults[1].name: 'a' is already the name of faults[0]; fault names must be unique");
  EXPECT_EQ(load_error(room_faults("  - {kind: camera_outage, name: '', at_s: 10}\nmission: {}\n")),
            "test.yaml:12:27: error: faults[0].name: must not be empty (or leave it out)");
  const Scenario s = load_scenario_from_string(room_faults("  - {kind: mote_off, name: unplugged, at_s: 10, mote: lamp}\n"),
                                               "test.yaml");
  const std::string written = write_scenario_yaml(s, {"test", 1});
  EXPECT_NE(written.find("name: \"unplugged\""), std::string::npos);
  EXPECT_EQ(load_scenario_from_string(written, "resolved.yaml").faults.at(0).name, "unplugged");
}

TEST(FaultSchedule, PowerFaultsOfOneMoteMustNotOverlapAndACameraOutageNeedsAMission) {
  EXPECT_EQ(load_error(room_faults("  - {kind: mote_off, at_s: 10, until_s: 50, mote: lamp}\n"
                                   "  - {kind: battery, at_s: 20, capacity_j: 1, mote: lamp}\n")),
            "test.yaml:13:21: error: faults[1]: overlaps faults[0] on mote 'lamp' (mote_off and battery faults of one mote "
            "must not overlap in time)");
  EXPECT_EQ(load_error(room_faults("  - {kind: mote_off, at_s: 10, until_s: 20, mote: lamp}\n"
                                   "  - {kind: mote_off, at_s: 20, until_s: 30, mote: lamp}\n")),
            "");
  EXPECT_EQ(load_error(room_faults("  - {kind: camera_outage, at_s: 10, until_s: 20}\n")),
            "test.yaml:12:5: error: faults[0]: camera_outage needs a mission (only a mission has a camera)");
}

TEST(FaultSchedule, AScenarioWithoutFaultsWritesNoFaultsKey) {
  const Scenario s = load_scenario_from_string(room_with(""), "test.yaml");
  EXPECT_TRUE(s.faults.empty());
  EXPECT_EQ(write_scenario_yaml(s, {"test", 1}).find("faults"), std::string::npos);
}

TEST(FaultSchedule, BadEntriesAreErrorsThatSayWhereAndWhat) {
  EXPECT_EQ(load_error(room_faults("  - {kind: mote_of, at_s: 1, mote: lamp}\n")),
            "test.yaml:12:6: error: faults[0].kind: unknown fault kind 'mote_of' (did you mean 'mote_off'?); expected one "
            "of: mote_off tx_power interference camera_outage kidnap slippery_floor blocked_passage object_moved battery");
  // A key of another kind is unknown here, and the message lists this kind's keys.
  EXPECT_EQ(load_error(room_faults("  - {kind: mote_off, at_s: 1, mote: lamp, loss_rate: 0.5}\n")),
            "test.yaml:12:43: error: faults[0]: unknown key 'loss_rate'; expected one of: kind name at_s until_s duration_s mote");
  EXPECT_EQ(load_error(room_faults("  - {kind: kidnap, at_s: 10, until_s: 20, to: {x: 1, y: 4}}\n")),
            "test.yaml:12:30: error: faults[0]: unknown key 'until_s'; expected one of: kind name at_s to");
  EXPECT_EQ(load_error(room_faults("  - {kind: mote_off, at_s: 1}\n")),
            "test.yaml:12:5: error: faults[0]: missing required key 'mote'");
  EXPECT_EQ(load_error(room_faults("  - {kind: mote_off, at_s: 1, mote: lamb}\n")),
            "test.yaml:12:31: error: faults[0].mote: 'lamb' is not the name of a smart object (one with a mote_id) "
            "(did you mean 'lamp'?)");
  EXPECT_EQ(load_error(room_faults("  - {kind: mote_off, at_s: 1, mote: crate}\n")),
            "test.yaml:12:31: error: faults[0].mote: 'crate' is not the name of a smart object (one with a mote_id)");
  EXPECT_EQ(load_error(room_faults("  - {kind: object_moved, at_s: 1, object: box, to: {x: 1, y: 4}}\n")),
            "test.yaml:12:35: error: faults[0].object: 'box' is not the name of an object");
  EXPECT_EQ(load_error(room_faults("  - {kind: camera_outage, at_s: 100}\n")),
            "test.yaml:12:27: error: faults[0].at_s: 100 s is not before the run's end (run.duration_s 100 s)");
  EXPECT_EQ(load_error(room_faults("  - {kind: camera_outage, at_s: -1}\n")),
            "test.yaml:12:33: error: faults[0].at_s: expected a number in [0, 10000000], got -1");
  EXPECT_EQ(load_error(room_faults("  - {kind: camera_outage, at_s: 10, until_s: 5}\n")),
            "test.yaml:12:37: error: faults[0].until_s: must be later than at_s (10.000000 s)");
  EXPECT_EQ(load_error(room_faults("  - {kind: camera_outage, at_s: 10, until_s: 150}\n")),
            "test.yaml:12:37: error: faults[0].until_s: the fault would end at 150 s, after the run's end (run.duration_s "
            "100 s); leave the end out for a fault that lasts to the end");
  EXPECT_EQ(load_error(room_faults("  - {kind: camera_outage, at_s: 10, until_s: 20, duration_s: 5}\n")),
            "test.yaml:12:50: error: faults[0]: give either until_s or duration_s, not both");
  EXPECT_EQ(load_error(room_faults("  - {kind: interference, at_s: 1, loss_rate: 0.5, area: {min: [4, 4], max: [7, 6]}}\n")),
            "test.yaml:12:51: error: faults[0].area: (4, 4) .. (7, 6) reaches outside world.bounds (0, 0) .. (6, 5)");
  EXPECT_EQ(load_error(room_faults("  - {kind: interference, at_s: 1, loss_rate: 1.5}\n")),
            "test.yaml:12:46: error: faults[0].loss_rate: expected a number in [0, 1], got 1.5");
  EXPECT_EQ(load_error(room_faults("  - {kind: slippery_floor, at_s: 1, slip: 0.3, area: {min: [2, 2], max: [1, 3]}}\n")),
            "test.yaml:12:54: error: faults[0].area: max must exceed min in x and in y");
  EXPECT_EQ(load_error(room_faults("  - {kind: tx_power, at_s: 1, mote: lamp, tx_power_dbm: -12}\n")),
            "test.yaml:12:43: error: faults[0].tx_power_dbm: not a CC2420 power level (0, -1, -3, -5, -7, -10, -15, -25)");
  EXPECT_EQ(load_error(room_faults("  - {kind: kidnap, at_s: 1, to: {x: 3, y: 1}}\n")),
            "test.yaml:12:29: error: faults[0].to: (3, 1) overlaps world.walls[0]");
  EXPECT_EQ(load_error(room_faults("  - {kind: kidnap, at_s: 1, to: {x: 9, y: 1}}\n")),
            "test.yaml:12:29: error: faults[0].to: (9, 1) is outside world.bounds (0, 0) .. (6, 5)");
  EXPECT_EQ(load_error(room_faults("  - {kind: kidnap, at_s: 1, to: {x: 5.9, y: 1}}\n")),
            "test.yaml:12:29: error: faults[0].to: (5.9, 1): the robot's body reaches outside world.bounds (0, 0) .. (6, 5)");
  EXPECT_EQ(load_error(room_faults("  - {kind: object_moved, at_s: 1, object: crate, to: {x: 3, y: 1}}\n")),
            "test.yaml:12:50: error: faults[0].to: (3, 1) puts 'crate' inside world.walls[0]");
  EXPECT_EQ(load_error(room_faults("  kind: mote_off\n")), "test.yaml:12:3: error: faults: expected a list, got a mapping");
}

// scenarios/faults/ holds the office with one fault each (base: ../office.yaml): every kind has one, each loads.
TEST(FaultSchedule, EveryKindHasAnOfficeScenarioInScenariosFaults) {
  std::set<FaultKind> covered;
  for (const auto& e : std::filesystem::directory_iterator("scenarios/faults")) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = load_scenario(e.path().string());
    EXPECT_EQ(s.name, e.path().stem().string());
    EXPECT_EQ(s.objects.size(), load_scenario("scenarios/office.yaml").objects.size()) << e.path();
    ASSERT_FALSE(s.faults.empty()) << e.path();
    for (const Fault& f : s.faults) covered.insert(f.kind);
  }
  for (const auto& k : fault_kinds()) EXPECT_TRUE(covered.count(k.kind)) << k.name << " has no scenario in scenarios/faults";
}

// `base:` (the scenarios of scenarios/faults are built on the office): the file's keys over the base's, its own name.
TEST(FaultSchedule, ABaseScenarioIsLaidUnderTheFileAndABadOneIsAnError) {
  const Scenario s = load_scenario_from_string("base: scenarios/mission_small.yaml\nrun: {duration_s: 50}\n", "small_50.yaml");
  EXPECT_EQ(s.name, "small_50");
  EXPECT_EQ(s.run.duration_s, 50.0);
  EXPECT_EQ(s.objects.size(), load_scenario("scenarios/mission_small.yaml").objects.size());
  EXPECT_TRUE(s.mission);
  const std::string missing = load_error("base: no_such.yaml\n");
  EXPECT_EQ(missing.rfind("test.yaml:1:7: error: base: file not found: 'no_such.yaml' (looked for ", 0), 0u) << missing;
  EXPECT_EQ(load_error("base: scenarios/mission_small.yaml\nfaults:\n  - {kind: mote_off, at_s: 1, mote: mug}\n"),
            "test.yaml:3:31: error: faults[0].mote: 'mug' is not the name of a smart object (one with a mote_id)");
}

}  // namespace
}  // namespace smartobj::sim::scenario
