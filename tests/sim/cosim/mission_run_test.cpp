// The mission inside a co-simulation, on the small scenario: the same seed gives the same files through
// every phase (not only exploration), a wanted-object list restricts the targets, and the camera outputs
// appear when asked for.
#include <gtest/gtest.h>

#include "tests/support/slurp.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/cosim/co_simulation.hpp"
#include "sim/output/run_record.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace smartobj::sim::cosim {
namespace {

namespace fs = std::filesystem;

using smartobj::test::slurp;

fs::path run_small(const scenario::Scenario& s, const std::string& tag) {
  CoSimulation cosim(s, {1, std::nullopt, "smartobj test"});
  const output::RunRecord record = cosim.run();
  const fs::path out = fs::temp_directory_path() / ("smartobj-mission-test-" + tag);
  output::write_run(record, out.string());
  return out;
}

TEST(MissionRun, SameSeedGivesIdenticalFilesThroughEveryPhase) {
  const scenario::Scenario s = scenario::load_scenario("scenarios/mission_small.yaml");
  const fs::path a = run_small(s, "a"), b = run_small(s, "b");
  for (const char* name : {"events.jsonl", "metrics.json", "map.png", "truth.tum"})
    EXPECT_EQ(slurp(a / name), slurp(b / name)) << name;
  const std::string events = slurp(a / "events.jsonl");
  for (const char* phase : {"mission_explored", "mission_target_chosen", "mission_discovery_mode", "mission_descriptors",
                            "mission_scan", "mission_mission_complete"})
    EXPECT_NE(events.find(phase), std::string::npos) << phase;
  EXPECT_TRUE(fs::exists(a / "maps")) << "map snapshots";
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(MissionRun, OnlyTheWantedObjectIsTargetedAndFramesAreWrittenWhenAsked) {
  scenario::Scenario s = scenario::load_scenario("scenarios/mission_small.yaml");
  s.mission->targets = {"cereal_box"};
  s.run.outputs.frames = true;
  const fs::path out = run_small(s, "wanted");
  const std::string events = slurp(out / "events.jsonl");
  EXPECT_NE(events.find("\"type\":\"mission_target_chosen\",\"mote\":1"), std::string::npos);
  EXPECT_EQ(events.find("\"type\":\"mission_target_chosen\",\"mote\":2"), std::string::npos);
  EXPECT_NE(events.find("mission_mission_complete"), std::string::npos);
  ASSERT_TRUE(fs::is_directory(out / "frames"));
  EXPECT_GT(std::distance(fs::directory_iterator(out / "frames"), fs::directory_iterator{}), 5);
  fs::remove_all(out);
}

}  // namespace
}  // namespace smartobj::sim::cosim
