// A log without bounds_m gets its environment box from its own data, not from a fixed default: every mote
// lies inside it, a mote far outside the old default box is mapped, and the summary warns that it was inferred.
#include "core/slam/replay_assumptions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/slam/inferred_bounds.hpp"
#include "core/slam/replay_meta.hpp"
#include "core/slam/replay_run.hpp"

namespace smartobj::core::slam {
namespace {

using common::Time;

// A U-shaped drive (30 m east, 20 m north, 20 m west, 0.1 m per 100 ms) with exact ranges to each mote every
// 0.5 s, and the truth.
ReplayLog l_shaped_log(const std::vector<std::pair<std::uint16_t, Eigen::Vector2d>>& motes) {
  ReplayLog log;
  log.source = "mem";
  double x = 0, y = 0, theta = 0;
  std::int64_t ms = 0;
  auto step = [&](double d, double turn) {
    ms += 100;
    theta += turn / 2;
    x += d * std::cos(theta);
    y += d * std::sin(theta);
    theta += turn / 2;
    log.events.emplace_back(ports::OdometryIncrement{Time::ms(ms), d, turn});
    log.truth_poses.push_back({Time::ms(ms), {x, y, theta}});
    if (ms % 500 == 0)
      for (const auto& [id, p] : motes) log.events.emplace_back(RangeRecord{Time::ms(ms), id, std::hypot(p.x() - x, p.y() - y)});
  };
  log.truth_poses.push_back({Time::zero(), {0, 0, 0}});
  for (int i = 0; i < 300; ++i) step(0.1, 0.0);
  for (int i = 0; i < 10; ++i) step(0.0, M_PI / 20);
  for (int i = 0; i < 200; ++i) step(0.1, 0.0);
  for (int i = 0; i < 10; ++i) step(0.0, M_PI / 20);
  for (int i = 0; i < 200; ++i) step(0.1, 0.0);
  for (const auto& [id, p] : motes) log.truth_motes[id] = {p.x(), p.y()};
  return log;
}

TEST(InferredBounds, HoldEveryMoteOfTheLog) {
  const std::vector<std::pair<std::uint16_t, Eigen::Vector2d>> motes{
      {1, {5, 3}}, {2, {45, 35}}, {3, {-12, 10}}, {4, {28, -9}}};
  const ReplayLog log = l_shaped_log(motes);
  RangeOnlySlamConfig config;
  (void)apply_replay_meta(log, config);
  const auto box = infer_bounds(log, config);
  ASSERT_TRUE(box);
  for (const auto& [id, p] : motes) EXPECT_TRUE(box->in_box(p.x(), p.y())) << "mote " << id;
  // ... and the path.
  EXPECT_TRUE(box->in_box(0, 0));
  EXPECT_TRUE(box->in_box(30, 20));
}

TEST(ReplayAssumptions, AnAbsurdRangeMakesTheInferredBoxAnErrorNotAHugePrior) {
  ReplayLog log = l_shaped_log({{7, {10, 5}}});
  log.source = "far.csv";
  log.events.emplace_back(RangeRecord{Time::s(999), 9, 1e300});  // a mote heard only at an absurd range
  RangeOnlySlamConfig config;
  (void)apply_replay_meta(log, config);
  try {
    (void)complete_replay_config(log, config);
    ADD_FAILURE() << "no error";
  } catch (const ReplayLogError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("far.csv: the motes' box inferred from the data reaches", 0), 0u) << e.what();
  }
}

TEST(InferredBounds, NeedSomethingToInferFrom) {
  ReplayLog empty;
  EXPECT_FALSE(infer_bounds(empty, RangeOnlySlamConfig{}));
}

TEST(ReplayAssumptions, AMoteOutsideTheDefaultBoxIsMappedWithTheInferredBox) {
  const ReplayLog log = l_shaped_log({{7, {26, 23}}});
  RangeOnlySlamConfig config;
  (void)apply_replay_meta(log, config);
  ASSERT_FALSE(RangeOnlySlamConfig{}.bounds.in_box(26, 23)) << "the mote must lie outside the default box";
  const ReplayAssumptions a = complete_replay_config(log, config);
  EXPECT_TRUE(a.bounds_inferred);
  EXPECT_FALSE(a.bounds_unknown);
  EXPECT_EQ(a.start, StartPoseSource::kFirstTruthPose);
  const ReplayResult r = run_replay(log, config, 3);
  ASSERT_EQ(r.motes.size(), 1u);
  ASSERT_TRUE(r.motes[0].initialised);
  EXPECT_LT(std::hypot(r.motes[0].mean.x() - 26, r.motes[0].mean.y() - 23), 1.0) << r.motes[0].mean.transpose();
  // The default box would have held it inside, metres off.
  RangeOnlySlamConfig boxed;
  (void)apply_replay_meta(log, boxed);
  const ReplayResult in_default_box = run_replay(log, boxed, 3);
  EXPECT_GT(std::hypot(in_default_box.motes[0].mean.x() - 26, in_default_box.motes[0].mean.y() - 23), 3.0);

  const auto lines = describe_assumptions(a, config);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("warning: no meta bounds_m: the motes' box is inferred from the data as", 0), 0u) << lines.back();
}

TEST(ReplayAssumptions, GivenBoundsAreKeptAndNotWarnedAbout) {
  ReplayLog log = l_shaped_log({{7, {10, 5}}});
  log.meta.push_back({"bounds_m", "-5,-5,40,30", 2});
  log.meta.push_back({"sigma_db", "5", 3});
  RangeOnlySlamConfig config;
  (void)apply_replay_meta(log, config);
  const ReplayAssumptions a = complete_replay_config(log, config);
  EXPECT_FALSE(a.bounds_inferred);
  EXPECT_DOUBLE_EQ(config.bounds.max_x, 40.0);
  EXPECT_EQ(a.settings_given, 1u);
  for (const auto& line : describe_assumptions(a, config)) EXPECT_NE(line.rfind("warning: ", 0), 0u) << line;
}

}  // namespace
}  // namespace smartobj::core::slam
