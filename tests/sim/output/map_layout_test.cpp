#include "sim/output/map_layout.hpp"

#include <gtest/gtest.h>

namespace smartobj::sim::output {
namespace {

TEST(RoundLength, IsOneTwoOrFiveTimesAPowerOfTenNotAboveTheLimit) {
  EXPECT_DOUBLE_EQ(round_length_m(1.0), 1.0);
  EXPECT_DOUBLE_EQ(round_length_m(1.99), 1.0);
  EXPECT_DOUBLE_EQ(round_length_m(4.5), 2.0);
  EXPECT_DOUBLE_EQ(round_length_m(7.0), 5.0);
  EXPECT_DOUBLE_EQ(round_length_m(0.3), 0.2);
  EXPECT_DOUBLE_EQ(round_length_m(12.0), 10.0);
}

TEST(ScaleBar, LengthInPixelsIsItsLabelledLengthAtThePicturesScale) {
  struct Case {
    double ppm;
    const char* label;
    int px;
  };
  // A 900 px plot: a bar of at most 180 px.
  for (const Case& c : {Case{20.0, "5 m", 100}, Case{37.5, "2 m", 75}, Case{80.0, "2 m", 160}, Case{150.0, "1 m", 150},
                        Case{800.0, "0.2 m", 160}}) {
    const ScaleBar bar = choose_scale_bar(c.ppm, 900);
    EXPECT_EQ(bar.label, c.label) << c.ppm;
    EXPECT_EQ(bar.length_px, c.px) << c.ppm;
    EXPECT_NEAR(bar.length_px, bar.length_m * c.ppm, 0.5) << c.ppm;
  }
}

TEST(MapLayout, TicksAreRoundAndAtLeastSixtyPixelsApart) {
  for (const double ppm : {10.0, 45.0, 80.0, 200.0}) {
    const MapLayout layout({{0, 0}, {20, 10}}, ppm, 10, 200);
    const double step = layout.tick_step_m();
    EXPECT_GE(step * ppm, 60.0 - 1e-9) << ppm;
    EXPECT_LT(step * ppm, 60.0 * 2.5 + 1e-9) << ppm;
    EXPECT_DOUBLE_EQ(round_length_m(step), step);
  }
}

TEST(MapLayout, WorldCornersMapInsideThePlotWithAMargin) {
  const MapLayout layout({{-2, 1}, {8, 6}}, 50.0, 12, 180);
  const cv::Rect plot = layout.plot();
  for (const cv::Point p : {layout.px(-2, 1), layout.px(8, 6)}) {
    EXPECT_GE(p.x, plot.x + 10);
    EXPECT_LE(p.x, plot.x + plot.width - 10);
    EXPECT_GE(p.y, plot.y + 10);
    EXPECT_LE(p.y, plot.y + plot.height - 10);
  }
  EXPECT_EQ(layout.px(8, 6).x - layout.px(-2, 6).x, 500);  // 10 m at 50 px/m
  EXPECT_GT(layout.px(0, 1).y, layout.px(0, 6).y);          // y up
  // Every legend cell lies inside the legend, inside the picture.
  for (int k = 0; k < 12; ++k) EXPECT_TRUE(layout.legend().contains(layout.legend_cell(k))) << k;
  EXPECT_LE(layout.legend().y + layout.legend().height, layout.image_size().height);
}

}  // namespace
}  // namespace smartobj::sim::output
