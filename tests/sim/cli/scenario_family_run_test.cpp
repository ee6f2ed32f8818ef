// Every scenario shipped in scenarios/ runs through the real smartobj binary, in a short form: 30 s
// simulated, to completion, with its run directory written and its resolved scenario valid again. A
// building that cannot start (a planner that finds no coverage route, a texture file that does not decode,
// a mote that does not fit its flash) fails here before anyone spends an hour on it.
//
// Cheap on a cold descriptor cache: a run builds every smart object's cloud before its first HELLO (the
// reply carries the cloud's block count, which the robot logs and plans its transfer by), so deferring
// the build to the first request would change the run. In 30 s the mission is still exploring (only
// mission_small, whose route is 8 m, gets to ask a mote for its cloud and scan for it), so the short form
// builds clouds from two reference views instead of the scenario's ring: a poorer cloud, the same code
// path, about 0.3 s of CPU per object instead of about 20 s (a 32-object floor: 10 s, not 10 min).
#include <gtest/gtest.h>

#include "tests/support/slurp.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/run_smartobj.hpp"
#include "tests/support/scenario_files.hpp"
#include "tests/support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

using smartobj::test::Result;
using smartobj::test::smartobj;

using smartobj::test::scenario_files;

constexpr double kShortDurationS = 30.0;

class ScenarioFamilyRuns : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioFamilyRuns, RunsShortToCompletionAndWritesItsOutputs) {
  const std::string path = GetParam();
  const fs::path out = smartobj::test::temp_path("smartobj-family-" + fs::path(path).stem().string());
  fs::remove_all(out);
  const Result run = smartobj("run " + path + " --quiet --duration " + std::to_string(kShortDurationS) + " --out " +
                              out.string() +
                              " --set 'mission.descriptors.distances_m=[1]' --set mission.descriptors.step_deg=180");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* f : {"scenario.yaml", "metrics.json", "events.jsonl", "truth.tum", "odometry.tum", "slam.tum",
                        "motes.csv", "replay.csv", "map.png", "timing.json"})
    EXPECT_TRUE(fs::is_regular_file(out / f) && fs::file_size(out / f) > 0) << path << ": " << f;

  const auto metrics = nlohmann::json::parse(smartobj::test::slurp(out / "metrics.json"));
  EXPECT_EQ(metrics["sim_time_s"].get<double>(), kShortDurationS) << path;
  // It set out and heard the motes around it: a robot stuck at its start, or deaf, is a broken building.
  EXPECT_GT(metrics["distance_m"].get<double>(), 1.0) << path;
  EXPECT_GT(metrics["discovery"]["motes_discovered"].get<int>(), 0) << path;

  const Result again = smartobj("validate " + (out / "scenario.yaml").string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  fs::remove_all(out);
}

std::string file_name(const ::testing::TestParamInfo<std::string>& info) {
  return fs::path(info.param).stem().string();
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ScenarioFamilyRuns, ::testing::ValuesIn(scenario_files()), file_name);

}  // namespace
