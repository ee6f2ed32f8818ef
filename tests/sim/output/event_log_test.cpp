// The event log writes "t" and "type" first and the fields in their order, only for the categories selected,
// into an unnamed file that the run directory copies in; a log that selects nothing has no file, and the file
// leaves nothing in its folder, whether the log is finished, moved or dropped.
#include "sim/output/event_log.hpp"

#include <gtest/gtest.h>

#include "tests/support/gunzip.hpp"
#include "tests/support/slurp.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::output {
namespace {

namespace fs = std::filesystem;
using core::common::Time;
using scenario::EventCategory;
using scenario::EventCompression;
using scenario::EventSelection;

// The finished log's bytes, as a run directory gets them.
fs::path copied(const EventLog& log, const fs::path& path) {
  log.copy_to(path);
  return path;
}

bool empty_folder(const fs::path& folder) { return fs::is_empty(folder); }

TEST(EventLog, WritesTimeAndTypeFirstThenTheFieldsInOrder) {
  test::ScratchDir dir;
  EventLog log(EventSelection::all(), EventCompression::kNone, dir.path());
  log.add(Time::ms(1500), EventCategory::kRobot, "collision", {{"x", 1.25}, {"y", -2.0}});
  log.add(Time::zero(), EventCategory::kRun, "run_start", {{"scenario", "a \"quoted\" name"}, {"seed", 7}});
  log.add(Time::s(3), EventCategory::kRun, "run_end");
  log.finish();
  ASSERT_TRUE(log.has_file());
  EXPECT_EQ(test::slurp(copied(log, dir / "events.jsonl")),
            "{\"t\":1.5,\"type\":\"collision\",\"x\":1.25,\"y\":-2.0}\n"
            "{\"t\":0.0,\"type\":\"run_start\",\"scenario\":\"a \\\"quoted\\\" name\",\"seed\":7}\n"
            "{\"t\":3.0,\"type\":\"run_end\"}\n");
  EXPECT_EQ(log.size(), 3u);
  EXPECT_EQ(log.file_name(), "events.jsonl");
}

TEST(EventLog, LogsOnlyTheSelectedCategories) {
  test::ScratchDir dir;
  EventLog log(EventSelection::none().with(EventCategory::kMission), EventCompression::kNone, dir.path());
  EXPECT_TRUE(log.wants(EventCategory::kMission));
  EXPECT_FALSE(log.wants(EventCategory::kRadio));
  log.add(Time::s(1), EventCategory::kRadio, "radio_tx", {{"frame", 1}});
  log.add(Time::s(2), EventCategory::kMission, "mission_scan", {{"mote", 3}, {"detail", "9 descriptors"}});
  log.finish();
  EXPECT_EQ(test::slurp(copied(log, dir / "events.jsonl")),
            "{\"t\":2.0,\"type\":\"mission_scan\",\"mote\":3,\"detail\":\"9 descriptors\"}\n");
  EXPECT_EQ(log.size(), 1u);
}

TEST(EventLog, SelectingNothingGivesNoFile) {
  EventLog log(EventSelection::none(), EventCompression::kNone, "/nonexistent-folder");
  EXPECT_FALSE(log.wants(EventCategory::kRun));
  log.add(Time::s(1), EventCategory::kRun, "run_start");
  log.finish();
  EXPECT_FALSE(log.has_file());
}

// More lines than the buffer holds, so the file is written in several pieces.
TEST(EventLog, AGzipLogHoldsTheSameLinesAsAPlainOne) {
  test::ScratchDir dir;
  EventLog plain(EventSelection::all(), EventCompression::kNone, dir.path());
  EventLog gz(EventSelection::all(), EventCompression::kGzip, dir.path());
  for (int i = 0; i < 40000; ++i)
    for (EventLog* log : {&plain, &gz})
      log->add(Time::ms(i), EventCategory::kRadio, "radio_rx", {{"frame", i}, {"power_dbm", -40.0 - i % 50 * 0.37}});
  plain.finish();
  gz.finish();
  const fs::path plain_file = copied(plain, dir / "events.jsonl");
  EXPECT_GT(fs::file_size(plain_file), std::size_t{2} << 20);
  EXPECT_EQ(test::gunzip(copied(gz, dir / "events.jsonl.gz")), test::slurp(plain_file));
  EXPECT_EQ(gz.file_name(), "events.jsonl.gz");
}

// The file has no name: nothing in the folder while the log is written, moved, finished or dropped, so a run
// that is killed leaves nothing behind, and nothing outside the run can delete the file under it.
TEST(EventLog, TheFileLeavesNothingInItsFolderAndFollowsAMove) {
  test::ScratchDir dir;
  {
    EventLog log(EventSelection::all(), EventCompression::kNone, dir.path());
    log.add(Time::s(1), EventCategory::kRun, "run_start");
    EXPECT_TRUE(empty_folder(dir.path()));
    EventLog moved = std::move(log);
    EXPECT_FALSE(log.has_file());
    moved.add(Time::s(2), EventCategory::kRun, "run_end");
    moved.finish();
    ASSERT_TRUE(moved.has_file());
    EXPECT_TRUE(empty_folder(dir.path()));
    EXPECT_EQ(test::slurp(copied(moved, test::temp_path("smartobj-event-log-moved.jsonl"))),
              "{\"t\":1.0,\"type\":\"run_start\"}\n{\"t\":2.0,\"type\":\"run_end\"}\n");
  }
  EXPECT_TRUE(empty_folder(dir.path()));
}

TEST(EventLog, AFolderWhereNoFileCanBeMadeIsNamed) {
  try {
    EventLog log(EventSelection::all(), EventCompression::kNone, "/nonexistent-folder");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the event log"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent-folder"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace smartobj::sim::output
