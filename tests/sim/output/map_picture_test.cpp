#include "sim/output/map_picture.hpp"

#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace smartobj::sim::output {
namespace {

scenario::Scenario small_plan() {
  scenario::Scenario s;
  s.bounds = {{0, 0}, {5, 4}};
  scenario::Wall wall;
  wall.points = {{0, 0}, {5, 0}, {5, 4}, {0, 4}};
  wall.closed = true;
  s.walls.push_back(wall);
  s.furniture.push_back({});
  s.furniture.back().pose = {2.5, 2.0, 0.0};
  scenario::SceneObject smart;
  smart.name = "cup";
  smart.mote_id = 12;
  smart.pose = {5.0, 4.0, 0.0};  // at the bounds' corner
  s.objects.push_back(smart);
  scenario::SceneObject dummy;
  dummy.name = "box";
  dummy.pose = {1.0, 1.0, 0.0};
  s.objects.push_back(dummy);
  return s;
}

core::io::Trajectory path_along_edges() {
  core::io::Trajectory t;
  for (const core::common::Pose2D p : {core::common::Pose2D{0, 0, 0}, {5, 0, 0}, {5, 4, 0}, {0, 4, 0}})
    t.push_back({core::common::Time::s(static_cast<std::int64_t>(t.size())), p});
  return t;
}

// Everything a map can hold, much of it on the bounds' edges and corners.
MapContent full_content(const scenario::Scenario& s) {
  MapContent c;
  c.scenario = &s;
  c.title = "a title long enough to need the room it has";
  c.paths.push_back({"true path", path_along_edges(), cv::Scalar(60, 170, 60)});
  c.poses.push_back({"robot (true)", {5.0, 4.0, 0.7}, cv::Scalar(60, 170, 60)});
  c.motes.push_back({"mote 12 with a long label", {5.0, 0.0}, 0.04, 0.0, 0.01});
  c.particle_clouds.push_back({{4.9, 3.9}, {5.0, 4.0}, {0.0, 0.0}});
  c.labels.push_back({"cup (labelled at the corner)", {5.0, 4.0}, true});
  c.labels.push_back({"box (wrong)", {0.0, 0.0}, false});
  return c;
}

bool border_is_white(const cv::Mat& img) {
  for (int x = 0; x < img.cols; ++x)
    for (const int y : {0, img.rows - 1})
      if (img.at<cv::Vec3b>(y, x) != cv::Vec3b(255, 255, 255)) return false;
  for (int y = 0; y < img.rows; ++y)
    for (const int x : {0, img.cols - 1})
      if (img.at<cv::Vec3b>(y, x) != cv::Vec3b(255, 255, 255)) return false;
  return true;
}

TEST(MapPicture, MarksAndTextsAtTheBoundsEdgesAreDrawnWhollyInside) {
  const scenario::Scenario s = small_plan();
  MapPictureInfo info;
  const cv::Mat img = draw_map(full_content(s), 80.0, &info);
  const cv::Rect whole(0, 0, img.cols, img.rows);
  ASSERT_FALSE(info.text_boxes.empty());
  for (const cv::Rect& box : info.text_boxes) EXPECT_EQ(box & whole, box) << box;
  // The label and mote texts beside the right-hand corners stay on the plot.
  int on_plot = 0;
  for (const cv::Rect& box : info.text_boxes) on_plot += (box & info.plot) == box;
  EXPECT_GE(on_plot, 4);  // the mote id, the mote's and both labels' texts
  EXPECT_TRUE(border_is_white(img));
}

TEST(MapPicture, ViewGrowsToHoldAnEstimateOutsideTheBounds) {
  const scenario::Scenario s = small_plan();
  MapContent c = full_content(s);
  c.motes.push_back({"diverged", {9.0, -3.0}, 0.01, 0.0, 0.01});
  const scenario::Bounds view = map_view(c);
  EXPECT_DOUBLE_EQ(view.max.x, 9.0);
  EXPECT_DOUBLE_EQ(view.min.y, -3.0);
  MapPictureInfo info;
  const cv::Mat img = draw_map(c, 80.0, &info);
  for (const cv::Rect& box : info.text_boxes) EXPECT_EQ(box & cv::Rect(0, 0, img.cols, img.rows), box);
  EXPECT_TRUE(border_is_white(img));
}

TEST(MapPicture, FarParticlesAndWideEllipsesAreClippedToThePlot) {
  const scenario::Scenario s = small_plan();
  const MapContent plain = full_content(s);
  MapContent spread = plain;
  spread.particle_clouds.push_back({{60.0, 60.0}, {-40.0, 2.0}});      // a wide prior's outliers
  spread.motes.push_back({"vague", {2.5, 2.0}, 400.0, 0.0, 400.0});   // a 60 m ellipse
  EXPECT_EQ(map_view(spread).min.x, map_view(plain).min.x);
  EXPECT_EQ(map_view(spread).max.y, map_view(plain).max.y);
  MapPictureInfo info;
  const cv::Mat a = draw_map(plain, 80.0, &info), b = draw_map(spread);
  ASSERT_EQ(a.size(), b.size());
  // Outside the plot (axes, title, legend) the two pictures are the same.
  cv::Mat outside(a.size(), CV_8UC1, cv::Scalar(255));
  outside(info.plot).setTo(0);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  diff.setTo(0, outside == 0);
  EXPECT_EQ(cv::countNonZero(diff), 0);
}

TEST(MapPicture, LegendListsEveryKindDrawnAndNoOther) {
  const scenario::Scenario s = small_plan();
  MapPictureInfo info;
  draw_map(full_content(s), 80.0, &info);
  const std::set<std::string> listed(info.legend.begin(), info.legend.end());
  EXPECT_EQ(listed.size(), info.legend.size());  // once each
  EXPECT_EQ(listed, (std::set<std::string>{"true path", "robot (true)", "wall", "furniture", "smart object (mote id)",
                                           "dummy object", "particle cloud", "mote estimate, 3-sigma ellipse",
                                           "label on its mote's object", "label elsewhere"}));

  scenario::Scenario bare = small_plan();
  bare.walls.clear();
  bare.furniture.clear();
  bare.objects.resize(1);
  MapContent c;
  c.scenario = &bare;
  c.paths.push_back({"SLAM", {}, cv::Scalar(200, 120, 0)});  // nothing of it drawn yet
  draw_map(c, 80.0, &info);
  EXPECT_EQ(info.legend, std::vector<std::string>{"smart object (mote id)"});
}

TEST(MapPicture, ScaleBarDrawnIsAsLongAsItsLabelSays) {
  const scenario::Scenario s = small_plan();
  for (const double ppm : {40.0, 80.0}) {
    MapPictureInfo info;
    const cv::Mat img = draw_map(full_content(s), ppm, &info);
    const int row = info.scale_bar_px.y + 1;
    int x = info.scale_bar_px.x, run = 0;
    while (x < img.cols && img.at<cv::Vec3b>(row, x) == cv::Vec3b(0, 0, 0)) ++x, ++run;
    EXPECT_EQ(run, info.scale_bar.length_px) << ppm;
    EXPECT_NEAR(run, info.scale_bar.length_m * ppm, 0.5) << ppm;
    EXPECT_EQ(img.at<cv::Vec3b>(row, info.scale_bar_px.x - 1), cv::Vec3b(255, 255, 255));
  }
}

TEST(MapPicture, FramesWithOneViewShareOneSizeWhateverTheyHold) {
  const scenario::Scenario s = small_plan();
  MapContent full = full_content(s);
  MapContent sparse = full;
  sparse.particle_clouds.clear();
  sparse.labels.clear();
  sparse.motes.clear();
  sparse.view = full.view = map_view(full);
  EXPECT_EQ(draw_map(full).size(), draw_map(sparse).size());
}

TEST(MapPicture, EqualContentGivesEqualPngBytes) {
  const scenario::Scenario s = small_plan();
  std::vector<std::uint8_t> a, b;
  cv::imencode(".png", draw_map(full_content(s)), a);
  cv::imencode(".png", draw_map(full_content(s)), b);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace smartobj::sim::output
