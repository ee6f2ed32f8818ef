// The mission inside a co-simulation, on the small scenario: the same seed gives the same files through
// every phase (not only exploration), a wanted-object list restricts the targets, and the camera outputs
// appear when asked for.
#include <gtest/gtest.h>

#include "tests/support/slurp.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "sim/cosim/co_simulation.hpp"
#include "sim/output/run_record.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::cosim {
namespace {

namespace fs = std::filesystem;

using smartobj::test::slurp;

fs::path run_small(const scenario::Scenario& s, const std::string& tag) {
  EXPECT_TRUE(s.run.outputs.events.has(scenario::EventCategory::kMission)) << "these tests read the mission's events";
  CoSimulation cosim(s, {1, std::nullopt, "smartobj test"});
  const output::RunRecord record = cosim.run();
  const fs::path out = smartobj::test::temp_path("smartobj-mission-test-" + tag);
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
                            "mission_scan", "mission_complete"})
    EXPECT_NE(events.find("\"type\":\"" + std::string(phase) + "\""), std::string::npos) << phase;
  EXPECT_TRUE(fs::exists(a / "maps")) << "map snapshots";
  // Recognition frames are JPEG: they decode, and the two runs wrote the same bytes.
  ASSERT_TRUE(fs::is_directory(a / "recognitions"));
  for (const auto& f : fs::directory_iterator(a / "recognitions")) {
    EXPECT_EQ(f.path().extension(), ".jpg") << f.path();
    EXPECT_FALSE(cv::imread(f.path().string()).empty()) << f.path();
    EXPECT_EQ(slurp(f.path()), slurp(b / "recognitions" / f.path().filename())) << f.path();
  }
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
  EXPECT_NE(events.find("\"type\":\"mission_complete\""), std::string::npos);
  ASSERT_TRUE(fs::is_directory(out / "frames"));
  EXPECT_GT(std::distance(fs::directory_iterator(out / "frames"), fs::directory_iterator{}), 5);
  fs::remove_all(out);
}

// A sweep turns back across the estimate's direction to reach its other side. With a frame spacing the frames
// of headings already looked at are not described again: fewer frames reach the recogniser, and the mission
// still completes.
TEST(MissionRun, AScanFrameSpacingSkipsHeadingsAlreadyDescribed) {
  scenario::Scenario s = scenario::load_scenario("scenarios/mission_small.yaml");
  const auto described = [&](double spacing_deg, const std::string& tag) {
    s.mission->scan_frame_spacing_rad = spacing_deg * 3.141592653589793 / 180.0;
    const fs::path out = run_small(s, tag);
    const auto metrics = nlohmann::json::parse(slurp(out / "metrics.json"));
    fs::remove_all(out);
    EXPECT_TRUE(metrics["mission"]["complete"].get<bool>()) << tag;
    return metrics["mission"]["frames_described"].get<int>();
  };
  const int all = described(0.0, "spacing-0"), spaced = described(20.0, "spacing-20");
  EXPECT_GT(all, 0);
  EXPECT_LT(spaced, all);
}

// A manufacturer that described its object with SIFT or ORB while the robot's own method is MoBIF: the mote's
// cloud is valid, only of another kind. The matcher compares like with like (it asserts the methods agree),
// so the robot describes that target's frames with the cloud's method; before, the first scan frame threw
// out of the frame handler and ended the run.
TEST(MissionRun, AnObjectDescribedWithAnotherMethodIsSearchedWithThatMethod) {
  for (const auto method : {core::vision::Method::kSift, core::vision::Method::kOrb}) {
    const std::string name(core::vision::method_name(method));
    SCOPED_TRACE(name);
    scenario::Scenario s = scenario::load_scenario("scenarios/mission_small.yaml");
    ASSERT_EQ(s.mission->descriptors.method, core::vision::Method::kMobif);
    s.mission->targets = {"shoe_box"};
    for (auto& o : s.objects)
      if (o.name == "shoe_box") o.descriptor_method = method;
    const fs::path out = run_small(s, "method-" + name);
    const std::string events = slurp(out / "events.jsonl");
    EXPECT_NE(events.find("\"type\":\"mission_descriptor_method\",\"mote\":2,\"detail\":\"a " + name + " cloud"),
              std::string::npos);
    EXPECT_NE(events.find("\"type\":\"mission_scan\",\"mote\":2"), std::string::npos);
    EXPECT_NE(events.find("\"type\":\"mission_complete\""), std::string::npos);
    fs::remove_all(out);
  }
}

// office.yaml, seed 7: at 204.5 s the robot stalls in the door from the west room to the south-east one, on
// its way to the laptop, its pose off by a few tenths of a metre. With max_learned_detour_m (the office sets 5 m) the door stays open in its plan and the
// leg is retried with the steering shifted across it; at 0 the stall becomes an obstacle in the door. Until
// that stall the two runs are the same.
TEST(MissionRun, AStallThatWouldCloseADoorIsRetriedShiftedNotLearned) {
  scenario::Scenario s = scenario::load_scenario("scenarios/office.yaml");
  ASSERT_TRUE(s.mission);
  ASSERT_GT(s.mission->max_learned_detour_m, 0.0);
  // The stall needs the drift of a robot without the floor compass, exploring by dead reckoning (with the
  // compass the pose is right in the door),
  // and the map of a filter with variances inflated for the correlated shadowing instead of the shadowing
  // tracked, motes still initialising placed at their clouds: the door logic is the same either way, and with
  // these settings seed 7 stalls in a door.
  s.mission->floor_compass = false;
  s.route.localisation = core::robot::Localisation::kDeadReckoning;
  s.slam.track_shadowing = false;
  s.slam.sigma_db = 5.0;
  s.slam.shadowing_decorrelation_m = 1.0;
  s.slam.pending_from_grid = false;  // the grid's mode for motes still initialising steers the robot elsewhere
  const auto run = [&](const std::string& tag) {
    CoSimulation cosim(s, {7, 210.0, "smartobj test"});
    const fs::path out = smartobj::test::temp_path("smartobj-mission-test-" + tag);
    output::write_run(cosim.run(), out.string());
    const std::string events = slurp(out / "events.jsonl");
    fs::remove_all(out);
    return events;
  };
  const std::string retried = run("door-retried");
  s.mission->max_learned_detour_m = 0.0;
  const std::string learned = run("door-learned");

  const auto veto = retried.find("not learned: it would close a passage");
  ASSERT_NE(veto, std::string::npos);
  EXPECT_NE(retried.find("steering shifted by", veto), std::string::npos);
  EXPECT_EQ(learned.find("not learned"), std::string::npos);
  const auto stall_line = retried.rfind('\n', veto) + 1;
  EXPECT_EQ(retried.substr(0, stall_line), learned.substr(0, stall_line));
  const std::string same_stall =
      R"json("t":204.5,"type":"mission_bump","mote":5,"detail":"obstacle learned at (3.62, 3.35)")json";
  EXPECT_NE(learned.find(same_stall, stall_line), std::string::npos);
}

}  // namespace
}  // namespace smartobj::sim::cosim
