// The event log writes "t" and "type" first and the fields in their order, only for the categories selected,
// into a file the run directory takes in; a log that selects nothing has no file, and a log dropped before
// its file was taken leaves nothing behind.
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

fs::path temp(const std::string& name) { return smartobj::test::temp_path("smartobj-event-log-test-" + name); }

TEST(EventLog, WritesTimeAndTypeFirstThenTheFieldsInOrder) {
  EventLog log(EventSelection::all(), EventCompression::kNone, temp("order"));
  log.add(Time::ms(1500), EventCategory::kRobot, "collision", {{"x", 1.25}, {"y", -2.0}});
  log.add(Time::zero(), EventCategory::kRun, "run_start", {{"scenario", "a \"quoted\" name"}, {"seed", 7}});
  log.add(Time::s(3), EventCategory::kRun, "run_end");
  log.finish();
  ASSERT_TRUE(log.file());
  EXPECT_EQ(test::slurp(*log.file()),
            "{\"t\":1.5,\"type\":\"collision\",\"x\":1.25,\"y\":-2.0}\n"
            "{\"t\":0.0,\"type\":\"run_start\",\"scenario\":\"a \\\"quoted\\\" name\",\"seed\":7}\n"
            "{\"t\":3.0,\"type\":\"run_end\"}\n");
  EXPECT_EQ(log.size(), 3u);
  EXPECT_EQ(log.file_name(), "events.jsonl");
}

TEST(EventLog, LogsOnlyTheSelectedCategories) {
  EventLog log(EventSelection::none().with(EventCategory::kMission), EventCompression::kNone, temp("selected"));
  EXPECT_TRUE(log.wants(EventCategory::kMission));
  EXPECT_FALSE(log.wants(EventCategory::kRadio));
  log.add(Time::s(1), EventCategory::kRadio, "radio_tx", {{"frame", 1}});
  log.add(Time::s(2), EventCategory::kMission, "mission_scan", {{"mote", 3}, {"detail", "9 descriptors"}});
  log.finish();
  EXPECT_EQ(test::slurp(*log.file()), "{\"t\":2.0,\"type\":\"mission_scan\",\"mote\":3,\"detail\":\"9 descriptors\"}\n");
  EXPECT_EQ(log.size(), 1u);
}

TEST(EventLog, SelectingNothingGivesNoFile) {
  const fs::path path = temp("none");
  fs::remove(path);
  EventLog log(EventSelection::none(), EventCompression::kNone, path);
  EXPECT_FALSE(log.wants(EventCategory::kRun));
  log.add(Time::s(1), EventCategory::kRun, "run_start");
  log.finish();
  EXPECT_FALSE(log.file());
  EXPECT_FALSE(fs::exists(path));
}

// More lines than the buffer holds, so the file is written in several pieces.
TEST(EventLog, AGzipLogHoldsTheSameLinesAsAPlainOne) {
  EventLog plain(EventSelection::all(), EventCompression::kNone, temp("plain"));
  EventLog gz(EventSelection::all(), EventCompression::kGzip, temp("gz"));
  for (int i = 0; i < 40000; ++i)
    for (EventLog* log : {&plain, &gz})
      log->add(Time::ms(i), EventCategory::kRadio, "radio_rx", {{"frame", i}, {"power_dbm", -40.0 - i % 50 * 0.37}});
  plain.finish();
  gz.finish();
  EXPECT_GT(fs::file_size(*plain.file()), std::size_t{2} << 20);
  EXPECT_EQ(test::gunzip(*gz.file()), test::slurp(*plain.file()));
  EXPECT_EQ(gz.file_name(), "events.jsonl.gz");
}

TEST(EventLog, TheFileGoesWithTheLogUnlessMovedAndFollowsAMove) {
  const fs::path path = temp("owned");
  {
    EventLog log(EventSelection::all(), EventCompression::kNone, path);
    log.add(Time::s(1), EventCategory::kRun, "run_start");
    EventLog moved = std::move(log);
    EXPECT_FALSE(log.file());
    moved.finish();
    ASSERT_TRUE(moved.file());
    EXPECT_TRUE(fs::exists(path));
  }
  EXPECT_FALSE(fs::exists(path)) << "a log dropped before its file was taken removes it";
}

}  // namespace
}  // namespace smartobj::sim::output
