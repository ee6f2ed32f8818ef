// The event log names each mission event by to_string: two types sharing a name would merge in the log.
#include "core/robot/mission_event.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace smartobj::core::robot {
namespace {

TEST(MissionEvent, EveryTypeHasItsOwnEventLogName) {
  std::vector<std::string> names;
  for (int t = 0; t <= static_cast<int>(MissionEventType::kComplete); ++t) {
    const std::string name = to_string(static_cast<MissionEventType>(t));
    EXPECT_NE(name, "?") << t;
    for (const auto& other : names) EXPECT_NE(name, other) << t;
    names.push_back(name);
  }
  EXPECT_STREQ(to_string(MissionEventType::kLabelled), "labelled");
}

}  // namespace
}  // namespace smartobj::core::robot
