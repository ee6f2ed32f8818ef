// Drives `smartobj mc` and `smartobj merge` as a user would: results independent of the number of
// workers, resume after an interruption (stale temporary folder, kill -9), shards merged = unsharded.
#include <gtest/gtest.h>

#include "tests/support/run_smartobj.hpp"
#include "tests/support/slurp.hpp"
#include "tests/support/scratch_dir.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using smartobj::test::Result;
using smartobj::test::smartobj;

std::string exe() { return smartobj::test::smartobj_exe(); }

using smartobj::test::slurp;

fs::path fresh(const std::string& name) {
  const fs::path p = smartobj::test::temp_path("smartobj-mc-test-" + name);
  fs::remove_all(p);
  return p;
}

const std::string kBatch =
    "mc scenarios/office.yaml --duration 2 --vary robot.odometry_error.wheel_sigma_per_sqrt_m=0.002,0.02 ";

// The reference: an uninterrupted batch with one worker. Made by each test that needs it, in a folder of
// its own, because ctest -j runs the tests as parallel processes.
fs::path reference(const std::string& test) {
  const fs::path p = fresh(test + "-ref");
  const Result r = smartobj(kBatch + "--runs 2 --jobs 1 --out " + p.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return p;
}

void expect_same_summary(const fs::path& a, const fs::path& b) {
  ASSERT_TRUE(fs::exists(a / "summary.md"));
  ASSERT_TRUE(fs::exists(b / "summary.md"));
  EXPECT_EQ(slurp(a / "summary.md"), slurp(b / "summary.md"));
  EXPECT_EQ(slurp(a / "summary.csv"), slurp(b / "summary.csv"));
  EXPECT_EQ(slurp(a / "runs.csv"), slurp(b / "runs.csv"));
}

// runs.csv: a header, then one row per run, variants in order and seeds ascending, each naming its variant and seed.
TEST(Mc, RunsTableHasOneRowPerRunOfEveryVariant) {
  const fs::path dir = fresh("runs-table");
  const Result r = smartobj(kBatch + "--runs 4 --jobs 2 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find((dir / "runs.csv").string()), std::string::npos) << r.output;
  std::istringstream csv(slurp(dir / "runs.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("variant,seed,", 0), 0u) << header;
  EXPECT_NE(header.find(",distance_m,"), std::string::npos) << header;
  const std::size_t columns = std::count(header.begin(), header.end(), ',');
  std::vector<std::string> keys;
  while (std::getline(csv, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
    keys.push_back(line.substr(0, line.find(',', line.find(',') + 1)));
  }
  const std::string v = "robot.odometry_error.wheel_sigma_per_sqrt_m=";
  EXPECT_EQ(keys, (std::vector<std::string>{v + "0.002,1", v + "0.002,2", v + "0.002,3", v + "0.002,4",
                                            v + "0.02,1", v + "0.02,2", v + "0.02,3", v + "0.02,4"}));
}

TEST(Mc, TwoWorkersGiveTheSameSummaryAsOne) {
  const fs::path ref = reference("j2");
  const fs::path two = fresh("j2");
  const Result r = smartobj(kBatch + "--runs 2 --jobs 2 --out " + two.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_summary(ref, two);
  const std::string v = "robot.odometry_error.wheel_sigma_per_sqrt_m=0.02";
  EXPECT_EQ(slurp(ref / "runs" / v / "seed-2" / "metrics.json"), slurp(two / "runs" / v / "seed-2" / "metrics.json"));
  EXPECT_NE(slurp(two / "summary.md").find("## Paired differences"), std::string::npos);
}

TEST(Mc, ResumeAfterAnInterruptionGivesTheUninterruptedSummary) {
  const fs::path ref = reference("resume");
  const fs::path dir = fresh("resume");
  ASSERT_EQ(smartobj(kBatch + "--runs 1 --jobs 2 --out " + dir.string()).exit_code, 0);  // a partial set
  const fs::path variant = dir / "runs" / "robot.odometry_error.wheel_sigma_per_sqrt_m=0.002";
  const fs::path stale = variant / ".seed-2.partial-99999";  // what a kill -9 during a write leaves
  fs::create_directories(stale);
  std::ofstream(stale / "metrics.json") << "{\"distance_m\": 1e9}";
  const Result r = smartobj(kBatch + "--runs 2 --jobs 2 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 already done, 2 to run"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(stale));
  expect_same_summary(ref, dir);
  // Nothing left to do: a third call runs nothing and writes the same summary.
  EXPECT_NE(smartobj(kBatch + "--runs 2 --out " + dir.string()).output.find("4 already done, 0 to run"), std::string::npos);
  expect_same_summary(ref, dir);
}

TEST(Mc, KillNineInTheMiddleThenRerunGivesTheUninterruptedSummary) {
  const fs::path ref = reference("kill");
  const fs::path dir = fresh("kill");
  // Whenever the kill lands (before, during or after a run's write), the rerun must complete the batch.
  const std::string cmd = exe() + " " + kBatch + "--runs 2 --jobs 2 --out " + dir.string() +
                          " >/dev/null 2>&1 & pid=$!; sleep 0.3; kill -9 $pid; wait $pid; exit 0";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Result r = smartobj(kBatch + "--runs 2 --jobs 2 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_summary(ref, dir);
}

TEST(Mc, ShardsRunOneAfterAnotherAndMergedGiveTheUnshardedSummary) {
  const fs::path ref = reference("shards");
  const fs::path s0 = fresh("shard0"), s1 = fresh("shard1"), s2 = fresh("shard2"), merged = fresh("merged");
  // Three shards of four runs: one shard gets a single run, so unequal shards are covered too.
  for (const auto& [i, dir] : {std::pair{0, s0}, std::pair{1, s1}, std::pair{2, s2}})
    ASSERT_EQ(smartobj(kBatch + "--runs 2 --shard " + std::to_string(i) + "/3 --out " + dir.string()).exit_code, 0);
  const Result m = smartobj("merge " + s0.string() + " " + s1.string() + " " + s2.string() + " --out " + merged.string());
  ASSERT_EQ(m.exit_code, 0) << m.output;
  expect_same_summary(ref, merged);
  // Merging again (identical duplicates) is harmless; a conflicting duplicate is an error naming both copies.
  EXPECT_EQ(smartobj("merge " + s0.string() + " --out " + merged.string()).exit_code, 0);
  std::ofstream(s1 / "runs" / "robot.odometry_error.wheel_sigma_per_sqrt_m=0.02" / "seed-1" / "metrics.json") << "{}\n";
  const Result bad = smartobj("merge " + s1.string() + " --out " + merged.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("conflicting duplicates"), std::string::npos) << bad.output;
}

TEST(Mc, BadFlagsAreUsageErrorsAndABadValueIsAScenarioErrorWithItsLocation) {
  const fs::path dir = fresh("errors");
  const std::string base = "mc scenarios/office.yaml --runs 1 --duration 1 --out " + dir.string() + " ";
  Result r = smartobj(base + "--vary robot.mass_kg");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("expected KEY=V1,V2"), std::string::npos) << r.output;
  r = smartobj(base + "--vary robot.wheel_bse_m=0.3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("robot.wheel_bse_m"), std::string::npos) << r.output;
  r = smartobj(base + "--vary robot.mass_kg.x=1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("robot.mass_kg.x"), std::string::npos) << r.output;
  r = smartobj(base + "--vary robot.wheel_base_m=0.3,-1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("office.yaml:"), std::string::npos) << r.output;
  EXPECT_EQ(smartobj(base + "--shard 2/2").exit_code, 1);
  EXPECT_EQ(smartobj(base + "--shard x").exit_code, 1);
  EXPECT_EQ(smartobj("mc scenarios/office.yaml --runs 0").exit_code, 1);
  // --vary takes one value per flag: a SCENARIO after it is still the scenario (here: nothing else is wrong
  // but the bad shard, so the usage error is the shard's, not "SCENARIO is required").
  r = smartobj("mc --vary robot.mass_kg=8,10 scenarios/office.yaml --shard 3/2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "runs"));  // nothing ran
}

TEST(Mc, AnotherDurationIntoTheSameFolderIsRefused) {
  const fs::path dir = fresh("manifest");
  ASSERT_EQ(smartobj("mc scenarios/office.yaml --runs 1 --duration 1 --out " + dir.string()).exit_code, 0);
  const Result r = smartobj("mc scenarios/office.yaml --runs 1 --duration 2 --out " + dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--duration"), std::string::npos) << r.output;
}

// The plots' Python: $SMARTOBJ_PYTHON when set, else python3 on PATH; a stand-in python3 that notes it ran.
TEST(Mc, PlotsUseSmartobjPythonElsePython3OnPathAndWarnWhenNeitherWorks) {
  const fs::path dir = fresh("python");
  ASSERT_EQ(smartobj("mc scenarios/office.yaml --runs 1 --duration 1 --out " + dir.string()).exit_code, 0);
  const fs::path on_path = dir / "on-path", chosen = dir / "chosen";
  for (const fs::path& bin : {on_path, chosen}) {
    fs::create_directories(bin);
    std::ofstream(bin / "python3") << "#!/bin/sh\necho \"$@\" > " << (bin / "ran").string() << "\n";
    fs::permissions(bin / "python3", fs::perms::owner_all);
  }
  const auto again = [&](const std::string& env) {
    const std::string cmd = "env " + env + " " + exe() + " mc scenarios/office.yaml --runs 1 --duration 1 --out " +
                            dir.string() + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    EXPECT_EQ(::pclose(pipe), 0) << out;  // plotting never fails the batch
    return out;
  };
  const std::string path = "PATH=" + on_path.string() + ":/usr/bin:/bin";
  again("-u SMARTOBJ_PYTHON " + path);
  EXPECT_NE(slurp(on_path / "ran").find("make_plots.py"), std::string::npos);
  fs::remove(on_path / "ran");
  again("SMARTOBJ_PYTHON=" + (chosen / "python3").string() + " " + path);
  EXPECT_NE(slurp(chosen / "ran").find("make_plots.py"), std::string::npos);
  EXPECT_FALSE(fs::exists(on_path / "ran"));
  std::string out = again("SMARTOBJ_PYTHON=/no/such/python " + path);
  EXPECT_NE(out.find("warning: no plots: SMARTOBJ_PYTHON=/no/such/python is not an executable file"), std::string::npos)
      << out;
  out = again("-u SMARTOBJ_PYTHON PATH=" + (dir / "empty").string());
  EXPECT_NE(out.find("warning: no plots: no python3 on PATH and SMARTOBJ_PYTHON is not set"), std::string::npos) << out;
  // A Python that cannot draw (here: exits 1) names itself and where its log is.
  std::ofstream(chosen / "python3") << "#!/bin/sh\nexit 1\n";
  out = again("SMARTOBJ_PYTHON=" + (chosen / "python3").string());
  EXPECT_NE(out.find("warning: no plots: " + (chosen / "python3").string() + " could not draw them"), std::string::npos)
      << out;
}

}  // namespace
