#include "bench/slam/log_cache.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/slam/run_export_source.hpp"
#include "bench/slam/synthetic_source.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::bench::slam {
namespace {

namespace fs = std::filesystem;

std::string text_of(const core::slam::ReplayLog& log) {
  std::ostringstream out;
  core::slam::write_replay_log(out, log);
  return out.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = smartobj::test::temp_path(name);
  fs::remove_all(dir);
  return dir;
}

TEST(LogCache, AMissingLogIsGeneratedSavedAndThenReplayedAsSaved) {
  const fs::path dir = fresh_dir("smartobj-log-cache-roundtrip");
  const SyntheticSource source(hall_config());
  const core::slam::ReplayLog generated = cached_or_generated(source, 3, 4.0, dir.string());
  const fs::path file = dir / "hall_4db_seed3.csv";
  ASSERT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file.string() + ".partial"));
  EXPECT_EQ(text_of(generated), text_of(source.generate(3, 4.0)));
  // A log that is there is read, not generated: change it and the change comes back.
  core::slam::ReplayLog edited = generated;
  edited.events.resize(edited.events.size() / 2);
  core::slam::write_replay_log_file(file.string(), edited);
  EXPECT_EQ(text_of(cached_or_generated(source, 3, 4.0, dir.string())), text_of(edited));
  fs::remove_all(dir);
}

TEST(LogCache, CameraFixesAndExclusionsInASavedLogAreNotReplayed) {
  const fs::path dir = fresh_dir("smartobj-log-cache-range-only");
  const SyntheticSource source(hall_config());
  core::slam::ReplayLog log = source.generate(1, 4.0);
  const core::common::Time t = core::slam::event_time(log.events.back());
  log.events.push_back(core::slam::CameraFix{t, 1, 2.0, 0.1, 0.05, 0.02});
  log.events.push_back(core::slam::MoteExclusion{t, 1, 3.0, 3.0, 1.0});
  fs::create_directories(dir);
  core::slam::write_replay_log_file((dir / "hall_4db_seed1.csv").string(), log);
  const core::slam::ReplayLog read = cached_or_generated(source, 1, 4.0, dir.string());
  EXPECT_EQ(read.events.size(), log.events.size() - 2);
  for (const auto& e : read.events) {
    EXPECT_FALSE(std::holds_alternative<core::slam::CameraFix>(e));
    EXPECT_FALSE(std::holds_alternative<core::slam::MoteExclusion>(e));
  }
  fs::remove_all(dir);
}

TEST(LogCache, AWholeLogKeepsItsCameraRowsAndRangesOnlyKeepsOdometryAndPackets) {
  const fs::path dir = fresh_dir("smartobj-log-cache-whole");
  const SyntheticSource source(hall_config());
  core::slam::ReplayLog log = source.generate(2, 4.0);
  const core::common::Time t = core::slam::event_time(log.events.back());
  log.events.push_back(core::slam::CameraFix{t, 1, 2.0, 0.1, 0.05, 0.02});
  log.events.push_back(core::slam::HeadingFix{t, 0.3, 0.01});
  log.events.push_back(core::slam::RangeRecord{t, 2, 4.5});
  fs::create_directories(dir);
  core::slam::write_replay_log_file((dir / "hall_4db_seed2.csv").string(), log);
  core::slam::ReplayLog read = cached_or_generated(source, 2, 4.0, dir.string(), LogContent::kWhole);
  EXPECT_EQ(text_of(read), text_of(log));
  keep_ranges_only(read);
  ASSERT_EQ(read.events.size(), log.events.size() - 2);
  EXPECT_TRUE(std::holds_alternative<core::slam::RangeRecord>(read.events.back()));
  for (const auto& e : read.events)
    EXPECT_TRUE(std::holds_alternative<core::ports::OdometryIncrement>(e) ||
                std::holds_alternative<core::slam::RangeObservation>(e) ||
                std::holds_alternative<core::slam::RangeRecord>(e));
  fs::remove_all(dir);
}

TEST(LogCache, AMalformedLogIsAnErrorNamingTheFile) {
  const fs::path dir = fresh_dir("smartobj-log-cache-malformed");
  fs::create_directories(dir);
  std::ofstream(dir / "hall_6db_seed0.csv") << "smartobj-replay,1\nrssi,5,1\n";
  const SyntheticSource source(hall_config());
  try {
    cached_or_generated(source, 0, 6.0, dir.string());
    FAIL() << "a malformed log was accepted";
  } catch (const core::slam::ReplayLogError& e) {
    EXPECT_NE(std::string(e.what()).find("hall_6db_seed0.csv:2:"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smartobj::bench::slam
