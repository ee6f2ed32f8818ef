#include "core/io/run_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/trajectory.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::core::io {
namespace {

namespace fs = std::filesystem;

TEST(RunDirectory, NothingAppearsUntilCommitAndAnAbandonedRunLeavesNothing) {
  const fs::path final_path = smartobj::test::temp_path("smartobj-rundir-test");
  fs::remove_all(final_path);
  {
    RunDirectory dir(final_path);
    dir.write_text("metrics.json", "{}");
    EXPECT_FALSE(fs::exists(final_path));
  }  // destroyed without commit: as if the run had failed
  EXPECT_FALSE(fs::exists(final_path));
  for (const auto& e : fs::directory_iterator(final_path.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".smartobj-rundir-test"), std::string::npos) << e.path();
}

TEST(RunDirectory, CommitReplacesAnEarlierRun) {
  const fs::path final_path = smartobj::test::temp_path("smartobj-rundir-replace");
  fs::remove_all(final_path);
  for (const char* content : {"first", "second"}) {
    RunDirectory dir(final_path);
    dir.write_text("a.txt", content);
    dir.commit();
  }
  std::ifstream in(final_path / "a.txt");
  std::string text;
  in >> text;
  EXPECT_EQ(text, "second");
  fs::remove_all(final_path);
}

TEST(Trajectory, TumLinesCarryTimePositionAndYawQuaternion) {
  const Trajectory t = {{core::common::Time::ms(1500), {1.0, 2.0, std::acos(-1.0) / 2}}};
  EXPECT_EQ(to_tum(t), "# timestamp tx ty tz qx qy qz qw\n"
                       "1.500000 1.000000 2.000000 0.000000 0.000000 0.000000 0.707106781 0.707106781\n");
}

}  // namespace
}  // namespace smartobj::core::io
