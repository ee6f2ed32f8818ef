// Label scoring keeps association (what the camera recognised) apart from placement (where the map put it).
#include "sim/cosim/object_scoring.hpp"

#include <gtest/gtest.h>

namespace smartobj::sim::cosim {
namespace {

scenario::SceneObject object(std::string name, std::optional<std::uint16_t> mote, double x, double y) {
  scenario::SceneObject o;
  o.name = std::move(name);
  o.mote_id = mote;
  o.pose = {x, y, 0.0};
  return o;
}

// A mug with mote 2 and a dummy 0.4 m east of it; a teapot (mote 4) far away.
scenario::Scenario office() {
  scenario::Scenario s;
  s.objects = {object("mug", 2, 1.0, 1.0), object("lamp_base", std::nullopt, 1.4, 1.0), object("teapot", 4, 5.0, 5.0)};
  return s;
}

core::robot::ObjectLabel label(std::uint16_t mote, double x, double y) {
  core::robot::ObjectLabel l;
  l.mote_id = mote;
  l.name = "m" + std::to_string(mote);
  l.position = {x, y};
  return l;
}

TEST(ObjectScoring, RightObjectRecognisedButMisplacedByDriftIsCorrectAndMisplaced) {
  const auto s = office();
  const auto l = label(2, 1.35, 1.0);  // the map drifted: nearer the dummy
  const auto v = judge_label(s, l, {{2, {1.03, 0.98}}});
  ASSERT_NE(v.recognised, nullptr);
  EXPECT_EQ(v.recognised->name, "mug");
  ASSERT_NE(v.placed_on, nullptr);
  EXPECT_EQ(v.placed_on->name, "lamp_base");
  EXPECT_TRUE(v.correct);
  EXPECT_FALSE(v.placed_right);
}

TEST(ObjectScoring, ADummyRecognisedIsAFalseLabelWhereverTheMapPutsIt) {
  const auto s = office();
  const auto v = judge_label(s, label(2, 1.0, 1.0), {{2, {1.42, 1.01}}});
  ASSERT_NE(v.recognised, nullptr);
  EXPECT_EQ(v.recognised->name, "lamp_base");
  EXPECT_FALSE(v.correct);
  EXPECT_TRUE(v.placed_right);
}

TEST(ObjectScoring, AnotherSmartObjectOrNothingOrNoSightingIsNotCredited) {
  const auto s = office();
  EXPECT_FALSE(judge_label(s, label(2, 1.0, 1.0), {{2, {5.1, 5.0}}}).correct);  // the teapot
  const auto nothing = judge_label(s, label(2, 1.0, 1.0), {{2, {3.0, 3.0}}});
  EXPECT_EQ(nothing.recognised, nullptr);
  EXPECT_FALSE(nothing.correct);
  EXPECT_FALSE(judge_label(s, label(2, 1.0, 1.0), {}).correct);  // no true pose on record
  EXPECT_FALSE(judge_label(s, label(2, 1.0, 1.0), {{4, {1.0, 1.0}}}).correct);  // another mote's sighting
}

TEST(ObjectScoring, CountsAndSummaryReportBothVerdicts) {
  const auto s = office();
  const std::vector<core::robot::ObjectLabel> labels = {label(2, 1.35, 1.0), label(4, 5.0, 5.1)};
  const SightingsInTruth seen = {{2, {1.0, 1.0}}, {4, {1.4, 1.0}}};  // mote 4's camera looked at the dummy
  const LabelCounts n = count_labels(s, labels, seen);
  EXPECT_EQ(n.false_labels, 1);
  EXPECT_EQ(n.misplaced_labels, 1);

  const core::slam::RangeOnlySlam slam({}, core::common::Rng::stream(1, "test.slam"));
  const auto objects = objects_json(s, labels, slam, seen, {});
  ASSERT_EQ(objects.size(), 2u);  // smart objects only
  EXPECT_TRUE(objects[0]["correct"].get<bool>());
  EXPECT_FALSE(objects[0]["placed_right"].get<bool>());
  EXPECT_NEAR(objects[0]["camera_error_m"].get<double>(), 0.0, 1e-12);
  EXPECT_FALSE(objects[1]["correct"].get<bool>());
  EXPECT_TRUE(objects[1]["placed_right"].get<bool>());
  const auto summary = mission_summary_json(objects, n, true, 100.0);
  EXPECT_EQ(summary["correct"].get<int>(), 1);
  EXPECT_EQ(summary["placed_right"].get<int>(), 1);
  EXPECT_EQ(summary["false_labels"].get<int>(), 1);
  EXPECT_EQ(summary["misplaced_labels"].get<int>(), 1);
}

}  // namespace
}  // namespace smartobj::sim::cosim
