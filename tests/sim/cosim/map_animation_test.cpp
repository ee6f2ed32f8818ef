#include "sim/cosim/map_animation.hpp"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "sim/cosim/co_simulation.hpp"
#include "sim/scenario/load_scenario.hpp"
#include "tests/support/slurp.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::cosim {
namespace {

namespace fs = std::filesystem;

fs::path run_office(bool map_video, const std::string& tag) {
  scenario::Scenario s = scenario::load_scenario("scenarios/office.yaml");
  s.run.outputs.map_video = map_video;
  s.run.outputs.map_video_period_s = 2.0;
  CoSimulation cosim(s, {5, 5.5, "smartobj test"});
  const output::RunRecord record = cosim.run();
  const fs::path out = smartobj::test::temp_path("smartobj-map-animation-test-" + tag);
  output::write_run(record, out.string());
  return out;
}

TEST(MapAnimation, VideoHasAFramePerPeriodAndTheEndAndIsByteIdenticalBetweenRuns) {
  const fs::path a = run_office(true, "a"), b = run_office(true, "b");
  ASSERT_TRUE(fs::exists(a / "map.mp4"));
  ASSERT_TRUE(fs::exists(a / "map.png"));
  EXPECT_EQ(smartobj::test::slurp(a / "map.mp4"), smartobj::test::slurp(b / "map.mp4"));
  cv::VideoCapture in((a / "map.mp4").string());
  ASSERT_TRUE(in.isOpened());
  // 5.5 s at 2 s: frames at 0, 2 and 4 s, and the end at 5.5 s.
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_COUNT), 4);
  EXPECT_DOUBLE_EQ(in.get(cv::CAP_PROP_FPS), MapAnimation::kFramesPerSecond);
  cv::Mat frame;
  int read = 0;
  while (in.read(frame)) ++read;
  EXPECT_EQ(read, 4);
  for (const auto& p : {a, b}) fs::remove_all(p);
}

TEST(MapAnimation, NoVideoUnlessAskedFor) {
  const fs::path out = run_office(false, "off");
  EXPECT_TRUE(fs::exists(out / "map.png"));
  EXPECT_FALSE(fs::exists(out / "map.mp4"));
  EXPECT_FALSE(fs::exists(out / "map.avi"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace smartobj::sim::cosim
