// Drives the real smartobj binary: exit codes, messages and the run directory, as a user sees them.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/slurp.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/run_smartobj.hpp"
#include "tests/support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

using smartobj::test::Result;
using smartobj::test::smartobj;

TEST(Cli, VersionAndHelpExitZero) {
  const Result v = smartobj("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find("smartobj "), std::string::npos);
  EXPECT_EQ(smartobj("--help").exit_code, 0);
  EXPECT_EQ(smartobj("run --help").exit_code, 0);
}

TEST(Cli, UsageErrorsExitOne) {
  EXPECT_EQ(smartobj("").exit_code, 1);
  EXPECT_EQ(smartobj("fly").exit_code, 1);
  EXPECT_EQ(smartobj("run").exit_code, 1);
  EXPECT_EQ(smartobj("run scenarios/office.yaml --seed banana").exit_code, 1);
  EXPECT_EQ(smartobj("run scenarios/office.yaml --duration -3").exit_code, 1);
}

TEST(Cli, ValidateAcceptsTheOfficeAndRejectsABadFileWithItsLocation) {
  const Result ok = smartobj("validate scenarios/office.yaml");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("8 smart"), std::string::npos) << ok.output;
  const Result bad = smartobj("validate tests/sim/scenario/malformed/unknown_key_nested.yaml");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("unknown_key_nested.yaml:"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("did you mean"), std::string::npos) << bad.output;
  EXPECT_EQ(smartobj("validate no/such/file.yaml").exit_code, 2);
}

TEST(Cli, RunWritesTheRunDirectoryAndABadScenarioWritesNothing) {
  const fs::path out = smartobj::test::temp_path("smartobj-cli-run");
  fs::remove_all(out);
  const Result r = smartobj("run scenarios/office.yaml --seed 4 --duration 5 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
  for (const char* f : {"scenario.yaml", "truth.tum", "odometry.tum", "events.jsonl", "metrics.json", "timing.json", "map.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  fs::remove_all(out);
  const Result bad = smartobj("run tests/sim/scenario/malformed/unknown_key_nested.yaml --out " + out.string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
}

// A run killed with -9 mid-way leaves nothing in the temporary folder (its event log is an unnamed file,
// sim/output/file_writer.hpp, which the kernel frees with the process) and no run directory.
TEST(Cli, ARunKilledMidWayLeavesNothingInTheTemporaryFolder) {
  const smartobj::test::ScratchDir tmp;  // the run's TMPDIR
  const fs::path out = smartobj::test::temp_path("smartobj-cli-killed-run");
  std::vector<std::string> args = {smartobj::test::smartobj_exe(), "run", "tests/regression/scenarios/corridor.yaml",
                                   "-q", "--set", "route.loop=true", "--duration", "1000000", "--out", out.string()};
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // the run, with its own temporary folder and its output silenced
    ::setenv("TMPDIR", tmp.path().c_str(), 1);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  // Wait until the run has its event log open (a descriptor into TMPDIR), at most a minute, unless it ends first.
  const fs::path fds = "/proc/" + std::to_string(pid) + "/fd";
  bool log_open = false, ended = false;
  int status = 0;
  for (int i = 0; i < 1200 && !log_open && !ended; ++i) {
    ended = ::waitpid(pid, &status, WNOHANG) == pid;
    std::error_code ec;
    for (fs::directory_iterator it(fds, ec), end; !ended && !ec && it != end; it.increment(ec))
      log_open = log_open || fs::read_symlink(it->path(), ec).string().starts_with(tmp.path().string());
    if (!log_open && !ended) ::usleep(50'000);
  }
  if (!ended) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  ASSERT_TRUE(log_open) << "the run never opened its event log (it ended with status " << status << ")";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  EXPECT_TRUE(fs::is_empty(tmp.path()));
  EXPECT_FALSE(fs::exists(out));
}

// run.outputs.events from the command line: a category alone logs only its types (and the resolved scenario
// says so); a misspelt one is an invalid scenario that lists the valid names.
TEST(Cli, SetSelectsTheEventCategoriesAndRefusesAnUnknownOne) {
  const fs::path out = smartobj::test::temp_path("smartobj-cli-events");
  fs::remove_all(out);
  const Result r = smartobj("run scenarios/office.yaml --duration 3 --set run.outputs.events=radio --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(smartobj::test::slurp(out / "events.jsonl"));
  int radio = 0;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(line.find(",\"type\":\"radio_"), line.find(',')) << line;
    ++radio;
  }
  EXPECT_GT(radio, 10);
  EXPECT_NE(smartobj::test::slurp(out / "scenario.yaml").find("\n    events: radio\n"), std::string::npos);
  fs::remove_all(out);
  const Result bad = smartobj("run scenarios/office.yaml --duration 3 --set run.outputs.events=radios --out " + out.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("got 'radios' (did you mean 'radio'?)"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("'none', 'default', 'all'"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

using smartobj::test::slurp;

// A mission that fuses camera fixes and floor-compass headings into SLAM (the office does) logs them in
// replay.csv, so its map replays exactly too.
TEST(Cli, ReplayOfAMissionWithCameraFixesReproducesItsMoteEstimatesExactly) {
  const fs::path dir = smartobj::test::temp_path("smartobj-cli-replay-fused");
  fs::remove_all(dir);
  ASSERT_EQ(smartobj("run scenarios/office.yaml --seed 3 --duration 130 --set mission.label_from_map=true --out " +
                     (dir / "run").string()).exit_code,
            0);
  ASSERT_NE(slurp(dir / "run" / "scenario.yaml").find("\n  fuse_camera: true\n"), std::string::npos)
      << "the office mission no longer fuses camera fixes: give this test a scenario that does";
  const std::string log = slurp(dir / "run" / "replay.csv");
  ASSERT_NE(log.find("\ncamera_fix,"), std::string::npos) << "no camera fix in 130 s: the test proves nothing";
  EXPECT_NE(log.find("\nheading_fix,"), std::string::npos) << "office.yaml's floor compass logged no heading fix";
  const Result r = smartobj("replay " + (dir / "run" / "replay.csv").string() + " --out " + (dir / "replay").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(dir / "run" / "motes.csv"), slurp(dir / "replay" / "motes.csv"));
  // A label from the map is the mote in the map: its error is the mote's final error, not the one it had
  // when it was labelled.
  const auto metrics = nlohmann::json::parse(slurp(dir / "run" / "metrics.json"));
  int in_map = 0;
  for (const auto& o : metrics["objects"]) {
    if (!o["in_map"].get<bool>()) continue;
    ++in_map;
    for (const auto& m : metrics["motes"])
      if (m["id"] == o["mote_id"]) {
        EXPECT_EQ(o["refined_error_m"], m["error_m"]) << o["name"];
        EXPECT_EQ(o["refined_crlb_m"], m["crlb_slam_m"]) << o["name"];
      }
  }
  EXPECT_GT(in_map, 0) << "no label in the map: the check proves nothing";
  fs::remove_all(dir);
}

// office.yaml, seed 5, explored by dead reckoning and swept only +-10 degrees round each estimate: the search for the
// shoe box (mote 6) fails from its 4 viewpoints (275.7 s). The mission tells SLAM the mote is not there (the mote is
// initialised again), the replay log holds the exclusion, and the replay still reproduces the map. The narrow sweep
// makes a failed search likely; which mote's fails depends on the order the mission visits them and on where SLAM
// then puts them.
TEST(Cli, AFailedSearchExcludesThePlaceAndTheReplayStillReproducesTheMap) {
  const fs::path dir = smartobj::test::temp_path("smartobj-cli-replay-excluded");
  fs::remove_all(dir);
  // Explored by dead reckoning, as when this seed was found to show a failed search.
  ASSERT_EQ(smartobj("run scenarios/office.yaml --seed 5 --duration 280 --set route.localisation=dead_reckoning "
                     "--set mission.scan_half_width=0.17 --out " +
                     (dir / "run").string())
                .exit_code,
            0);
  ASSERT_NE(slurp(dir / "run" / "scenario.yaml").find("\n  not_seen_radius_m: 1\n"), std::string::npos)
      << "the office mission no longer excludes failed searches: give this test a scenario that does";
  EXPECT_NE(slurp(dir / "run" / "events.jsonl").find("\"type\":\"mission_excluded\",\"mote\":6,"), std::string::npos);
  const std::string log = slurp(dir / "run" / "replay.csv");
  ASSERT_NE(log.find("\nexclusion,"), std::string::npos) << "no exclusion in 280 s: the test proves nothing";
  const auto metrics = nlohmann::json::parse(slurp(dir / "run" / "metrics.json"));
  bool excluded_mote_found = false;
  for (const auto& m : metrics["motes"])
    if (m["id"] == 6) {
      excluded_mote_found = true;
      // Excluded while still initialising it stays out of the map; a mapped mote would be initialised again.
      EXPECT_TRUE(m["est_xy"].is_null() || m["reinitialisations"].get<int>() >= 1) << m.dump();
    }
  EXPECT_TRUE(excluded_mote_found) << "mote 6 is not in metrics.json's motes";
  const Result r = smartobj("replay " + (dir / "run" / "replay.csv").string() + " --out " + (dir / "replay").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(dir / "run" / "motes.csv"), slurp(dir / "replay" / "motes.csv"));
  fs::remove_all(dir);
}

TEST(Cli, ReplayOfAnExportedRunReproducesItsMoteEstimatesExactly) {
  const fs::path run = smartobj::test::temp_path("smartobj-cli-replay-run");
  const fs::path replay = smartobj::test::temp_path("smartobj-cli-replay-out");
  fs::remove_all(run);
  fs::remove_all(replay);
  ASSERT_EQ(smartobj("run scenarios/office.yaml --seed 5 --duration 40 --out " + run.string()).exit_code, 0);
  const Result r = smartobj("replay " + (run / "replay.csv").string() + " --out " + replay.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string live = slurp(run / "motes.csv"), replayed = slurp(replay / "motes.csv");
  EXPECT_GT(std::count(live.begin(), live.end(), '\n'), 1) << "the run mapped no mote: the test proves nothing";
  EXPECT_EQ(live, replayed);
  fs::remove_all(run);
  fs::remove_all(replay);
}

TEST(Cli, ReplayRejectsAMalformedLogWithItsLine) {
  const smartobj::test::ScratchDir scratch;
  const fs::path log = scratch.path() / "bad-replay.csv", out = scratch.path() / "out";
  std::ofstream(log) << "smartobj-replay,1\nodom,100,0.1\n";
  const Result r = smartobj("replay " + log.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(":2:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// A misspelled setting in a log's meta rows must not replay as if it said nothing.
TEST(Cli, ReplayRejectsAMisspelledMetaKeyNamingItsLineAndTheNearestKey) {
  const smartobj::test::ScratchDir scratch;
  const fs::path log = scratch.path() / "misspelled-replay.csv", out = scratch.path() / "out";
  std::ofstream(log) << "smartobj-replay,2\nmeta,source,test\nmeta,sigma_dB,5\nodom,100,0.1,0\n";
  const Result r = smartobj("replay " + log.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(log.string() + ":3: meta sigma_dB: unknown key (did you mean 'sigma_db'?)"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// A log that gives no environment box: the replay infers one from the data, says so, and records it; a
// mote it has not mapped has no coordinates in motes.csv; the trajectory is scored against the truth.
TEST(Cli, ReplayWithoutBoundsInfersThemWarnsAndScoresTheTrajectory) {
  const fs::path log = smartobj::test::temp_path("smartobj-unbounded-replay.csv");
  const fs::path out = smartobj::test::temp_path("smartobj-unbounded-replay-out");
  fs::remove_all(out);
  {
    std::ofstream f(log);
    f << "smartobj-replay,2\ntruth_pose,0,0,0,0\n";
    for (int i = 1; i <= 50; ++i) {
      const double x = 0.1 * i;
      f << "odom," << i * 100000000LL << ",0.1,0\ntruth_pose," << i * 100000000LL << "," << x << ",0,0\n";
      if (i % 5 == 0) f << "range," << i * 100000000LL << ",4," << std::hypot(30.0 - x, 25.0) << "\n";
    }
  }
  const Result r = smartobj("replay " + log.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: no meta bounds_m: the motes' box is inferred from the data as"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("map frame: origin at (0.00, 0.00) m, heading 0.000 rad, from the first truth_pose"),
            std::string::npos) << r.output;
  const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
  EXPECT_TRUE(m["bounds_inferred"].get<bool>());
  const auto box = m["bounds_m"];
  EXPECT_LT(box[0].get<double>(), 0.0);
  EXPECT_GT(box[3].get<double>(), 25.0) << "the only mote, 25 m from a straight path, must be inside the box";
  EXPECT_NEAR(m["trajectory_errors"]["slam"]["ate"]["translation_m"]["max"].get<double>(), 0.0, 1e-3);
  // Ten ranges along a straight line cannot place the mote: it is reported as not mapped, without coordinates.
  const std::string motes = slurp(out / "motes.csv");
  EXPECT_NE(motes.find("\n4,initialising,,,,,,,"), std::string::npos) << motes;
  fs::remove_all(out);
  fs::remove(log);
}

TEST(Cli, RenderWritesAFrameAndBlurNeedsMoreSubframes) {
  const fs::path sharp = smartobj::test::temp_path("smartobj-render-sharp.png");
  const fs::path blurred = smartobj::test::temp_path("smartobj-render-blur.png");
  const Result a = smartobj("render scenarios/office.yaml --pose 1.0,1.5,0.9 --out " + sharp.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_NE(a.output.find("640x480"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find(" 1 sub-frame"), std::string::npos) << a.output;
  const Result b = smartobj("render scenarios/office.yaml --pose 1.0,1.5,0.9 --velocity 0,1.5 --exposure-ms 20 --out " +
                            blurred.string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(b.output.find(" 1 sub-frame"), std::string::npos) << b.output;
  EXPECT_GT(fs::file_size(sharp), 1000u);
  EXPECT_EQ(smartobj("render scenarios/office.yaml --pose 1,2 --out x.png").exit_code, 1);
  fs::remove(sharp);
  fs::remove(blurred);
}

}  // namespace

namespace {

TEST(Cli, CloudBuildsMoteBlocksFromRenderedReferenceViews) {
  const fs::path out = smartobj::test::temp_path("smartobj-cloud-mug.csv");
  fs::remove(out);
  const Result r = smartobj("cloud scenarios/office.yaml --object mug --distances 1 --step-deg 90 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("from 4 reference views"), std::string::npos) << r.output;
  std::ifstream in(out);
  std::string line;
  int blocks = 0;
  while (std::getline(in, line))
    if (!line.empty() && line[0] >= '0' && line[0] <= '9') ++blocks;
  EXPECT_GT(blocks, 10) << "a textured mug seen from four sides must give more than a handful of descriptors";
  fs::remove(out);
  EXPECT_EQ(smartobj("cloud scenarios/office.yaml --object unicorn --out " + out.string()).exit_code, 1);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

TEST(Cli, RunTakesAGlobOfScenariosAndWritesOneDirectoryEach) {
  const fs::path dir = smartobj::test::temp_path("smartobj-cli-batch-in");
  const fs::path out = smartobj::test::temp_path("smartobj-cli-batch-out");
  fs::remove_all(dir);
  fs::remove_all(out);
  fs::create_directories(dir);
  fs::copy_file("scenarios/office.yaml", dir / "a.yaml");
  fs::copy_file("tests/regression/scenarios/corridor.yaml", dir / "b.yaml");
  const Result r = smartobj("run '" + (dir / "*.yaml").string() + "' --duration 2 --seed 3 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "office-seed3" / "metrics.json")) << r.output;
  std::size_t runs = 0;
  for (const auto& e : fs::directory_iterator(out)) runs += fs::exists(e.path() / "metrics.json");
  EXPECT_EQ(runs, 2u) << r.output;
  fs::remove_all(dir);
  fs::remove_all(out);
}

}  // namespace

namespace {

// stdout alone (stderr dropped): what --quiet must keep empty.
std::string stdout_of(const std::string& args) {
  const char* build = std::getenv("SMARTOBJ_BUILD_DIR");
  const std::string exe = std::string(build ? build : "build/release") + "/sim/cli/smartobj";
  FILE* pipe = ::popen((exe + " " + args + " 2>/dev/null").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  ::pclose(pipe);
  return out;
}

const std::string kSmall = "run scenarios/mission_small.yaml --duration 1 ";

TEST(Cli, RunSetsScenarioKeysByTheirDottedPathsAndTheResolvedScenarioHoldsThem) {
  const fs::path out = smartobj::test::temp_path("smartobj-cli-set");
  fs::remove_all(out);
  const std::string yaml = slurp("scenarios/mission_small.yaml");
  ASSERT_NE(yaml.find("\nslam:\n  sigma_db: 8\n"), std::string::npos) << "the test sets a value the file holds";
  ASSERT_EQ(yaml.find("viewpoints"), std::string::npos) << "and one it leaves to its default";
  const Result r = smartobj(kSmall + "--set slam.sigma_db=5 --set mission.viewpoints=2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string resolved = slurp(out / "scenario.yaml");
  EXPECT_NE(resolved.find("\n  sigma_db: 5\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("\n  viewpoints: 2\n"), std::string::npos) << resolved;
  fs::remove_all(out);
}

TEST(Cli, RunSetRejectsAnUnknownKeyByNameAndAMalformedArgumentAsUsage) {
  const fs::path out = smartobj::test::temp_path("smartobj-cli-set-bad");
  fs::remove_all(out);
  Result r = smartobj(kSmall + "--set slam.sigma_bd=5 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "scenarios/mission_small.yaml: error: --set slam.sigma_bd: not accepted by scenarios/mission_small.yaml "
            "once added: slam: unknown key 'sigma_bd' (did you mean 'sigma_db'?) (line:column of the document "
            "rewritten by --set)\n");
  r = smartobj(kSmall + "--set slam.sigma_db.x=1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "scenarios/mission_small.yaml: error: --set slam.sigma_db.x: 'slam.sigma_db' is a value, not a section; "
            "it has no key 'x'\n");
  // A value the file holds is replaced in place, so the loader's error points at its line in the file.
  r = smartobj(kSmall + "--set slam.sigma_db=-1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("scenarios/mission_small.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\n  (with --set slam.sigma_db=-1)\n"), std::string::npos) << r.output;
  r = smartobj(kSmall + "--set slam.sigma_db --out " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.output, "run: error: --set 'slam.sigma_db': expected KEY=VALUE (e.g. slam.sigma_db=5)\n");
  EXPECT_EQ(smartobj(kSmall + "--set =5 --out " + out.string()).exit_code, 1);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, RunQuietPrintsNothingVerboseSaysWhatStartsAndTheDefaultIsOneLine) {
  const fs::path out = smartobj::test::temp_path("smartobj-cli-quiet");
  fs::remove_all(out);
  const std::string args = kSmall + "--out " + out.string();
  const Result quiet = smartobj(args + " --quiet");
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.output, "");
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  const std::string line = stdout_of(args);
  EXPECT_EQ(line.rfind("scenarios/mission_small.yaml: 0 of 2 objects recognised on their own motes, 0 false labels; "
                       "mean error by radio ", 0),
            0u)
      << line;
  EXPECT_NE(line.find(", by camera none; 1.0 s simulated in "), std::string::npos) << line;
  EXPECT_NE(line.find(" s wall (set-up "), std::string::npos) << line;
  EXPECT_NE(line.find(" s); outputs in " + out.string() + "\n"), std::string::npos) << line;
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << line;
  const Result verbose = smartobj(args + " --verbose");
  EXPECT_EQ(verbose.exit_code, 0);
  EXPECT_NE(verbose.output.find("scenarios/mission_small.yaml: running mission_small, seed 1, 1 s simulated\n"),
            std::string::npos)
      << verbose.output;
  EXPECT_EQ(stdout_of(args + " --verbose").rfind("scenarios/mission_small.yaml: 0 of 2 objects", 0), 0u);
  // Errors still reach stderr when quiet.
  EXPECT_EQ(smartobj(kSmall + "--quiet --set slam.sigma_db").output,
            "run: error: --set 'slam.sigma_db': expected KEY=VALUE (e.g. slam.sigma_db=5)\n");
  EXPECT_EQ(smartobj(args + " --quiet --verbose").exit_code, 1);
  fs::remove_all(out);
}

}  // namespace

namespace {

// --version names the commit when the program was built from a git checkout (the tests run in the source tree),
// and every run records the same string in its resolved scenario.
TEST(Cli, VersionNamesTheCommitAndTheResolvedScenarioRecordsTheSameProgram) {
  const Result v = smartobj("--version");
  ASSERT_EQ(v.exit_code, 0);
  const std::regex form(R"(smartobj [0-9]+\.[0-9]+\.[0-9]+( \(git [0-9a-f]{4,40}\))?\n)");
  EXPECT_TRUE(std::regex_match(v.output, form)) << v.output;
  if (fs::exists(".git")) {
    EXPECT_NE(v.output.find(" (git "), std::string::npos) << v.output;
  }
  const fs::path out = smartobj::test::temp_path("smartobj-cli-version");
  fs::remove_all(out);
  ASSERT_EQ(smartobj("run scenarios/mission_small.yaml --duration 1 --quiet --out " + out.string()).exit_code, 0);
  const std::string program = v.output.substr(0, v.output.size() - 1);
  EXPECT_NE(slurp(out / "scenario.yaml").find("\n# program: " + program + "\n"), std::string::npos)
      << slurp(out / "scenario.yaml");
  fs::remove_all(out);
}

}  // namespace

namespace {

// A smart object's name is cut to the 16 bytes a HELLO reply holds; a cut inside a character made text that
// the event log refused, and every run with such a name failed.
TEST(Cli, RunsAScenarioWhoseObjectNameIsLongerThanAHelloAndNotAscii) {
  std::string text = smartobj::test::slurp("scenarios/mission_small.yaml");
  const std::string name = "{name: cereal_box,";
  ASSERT_NE(text.find(name), std::string::npos);
  text.replace(text.find(name), name.size(), "{name: Kaffeebecher_gr\xC3\xBCn,");
  const smartobj::test::ScratchDir dir;
  std::ofstream(dir / "utf8.yaml") << text;
  const Result r = smartobj("run " + (dir / "utf8.yaml") + " --duration 5 --quiet --out " + (dir / "run"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(smartobj::test::slurp(dir.path() / "run" / "metrics.json").find("Kaffeebecher_gr\xC3\xBCn"), std::string::npos);
}

}  // namespace

namespace {

// Numeric flags are checked like the settings they stand for, before anything runs (exit 1, usage).
TEST(Cli, NumericFlagsOutsideTheirSettingsRangeOrNotFiniteAreUsageErrorsWithTheRange) {
  const smartobj::test::ScratchDir dir;
  const std::string png = dir / "x.png", cloud = dir / "c", generated = dir / "g.yaml", batch = dir / "mc";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run scenarios/mission_small.yaml --duration 1e10", "--duration: expected a number in [0.001, 10000000], got 1e+10"},
      {"run scenarios/mission_small.yaml --duration 1e300", "--duration: expected a number in [0.001, 10000000], got 1e+300"},
      {"run scenarios/mission_small.yaml --duration nan", "--duration: expected a number in [0.001, 10000000], got 'nan'"},
      {"run scenarios/mission_small.yaml --seed -1", "--seed: expected an integer in [0, 9000000000000000], got '-1'"},
      {"mc scenarios/mission_small.yaml --runs 1000000000", "--runs: expected an integer in [1, 1000000], got '1000000000'"},
      {"mc scenarios/mission_small.yaml --duration inf", "--duration: expected a number in [0.001, 10000000], got 'inf'"},
      {"render scenarios/mission_small.yaml --pose nan,0,0 --out " + png, "--pose: expected a number, got 'nan'"},
      {"render scenarios/mission_small.yaml --pose 1,1,0 --velocity inf,0 --out " + png, "--velocity: expected a number, got 'inf'"},
      {"render scenarios/mission_small.yaml --pose 1,1,0 --exposure-ms 1e300 --out " + png,
       "--exposure-ms: expected a number in [0.01, 1000], got 1e+300"},
      {"cloud scenarios/mission_small.yaml --object cereal_box --budget-bytes -1 --out " + cloud,
       "--budget-bytes: expected an integer in [1024, 1048576], got '-1'"},
      {"cloud scenarios/mission_small.yaml --object cereal_box --budget-bytes 1 --out " + cloud,
       "--budget-bytes: expected an integer in [1024, 1048576], got '1'"},
      {"generate --seed -3 --out " + generated, "--seed: expected an integer in [0, 9000000000000000], got '-3'"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = smartobj(args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(r.output.rfind(message + "\n", 0), 0u) << args << "\n" << r.output;
  }
  const Result seeds = smartobj("mc scenarios/mission_small.yaml --runs 5 --seed-base 8999999999999999 --out " + batch);
  EXPECT_EQ(seeds.exit_code, 1);
  EXPECT_EQ(seeds.output, "mc: error: --seed-base 8999999999999999 + 5 runs goes past the largest seed, 9000000000000000\n");
  const Result big = smartobj("mc scenarios/mission_small.yaml --runs 1000000 --vary run.seed=1..20 --out " + batch);
  EXPECT_EQ(big.exit_code, 1);
  EXPECT_EQ(big.output, "mc: error: 20 variant(s) x 1000000 runs is more than 10000000 runs in one batch; give fewer seeds or variants\n");
  EXPECT_FALSE(fs::exists(batch));
}

}  // namespace
