#include "sim/output/picture_text.hpp"

#include <gtest/gtest.h>

namespace smartobj::sim::output {
namespace {

const std::string kCaption = "t=123.45 s  mote 7 'coffee tin' (refine): 41 inliers of 57, 1.23 m, bearing -12.3 deg";

TEST(WrapText, LinesFitTheWidthAndKeepEveryWordInOrder) {
  const std::vector<std::string> lines = wrap_text(kCaption, 200, 0.5);
  ASSERT_GT(lines.size(), 1u);
  std::string joined;
  for (const auto& l : lines) {
    EXPECT_LE(text_box(l, {0, 0}, 0.5).width - 2, 200) << l;
    joined += (joined.empty() ? "" : " ") + l;
  }
  std::string single_spaced = kCaption;
  single_spaced.replace(single_spaced.find("s  mote"), 7, "s mote");
  EXPECT_EQ(joined, single_spaced);
}

TEST(DrawTextInside, TextAnchoredPastTheEdgeIsMovedInside) {
  cv::Mat img(100, 120, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(10, 10, 100, 80);
  for (const cv::Point at : {cv::Point(105, 12), cv::Point(-30, 200), cv::Point(60, 50)}) {
    const cv::Rect box = draw_text_inside(img, "label", at, 0.45, cv::Scalar(0, 0, 0), area);
    EXPECT_EQ(box & area, box) << at;
  }
}

// The text columns of a caption band: none reaches the frame's last pixel columns, where a cut-off caption ends.
bool ink_at_right_edge(const cv::Mat& img, int band) {
  for (int y = 0; y < band; ++y)
    for (int x = img.cols - 3; x < img.cols; ++x)
      if (img.at<cv::Vec3b>(y, x) != cv::Vec3b(0, 0, 0)) return true;
  return false;
}

TEST(CaptionBand, LongCaptionWrapsToTheFrameWidthInsteadOfBeingCut) {
  for (const int width : {160, 320, 640}) {
    cv::Mat img(240, width, CV_8UC3, cv::Scalar(90, 90, 90));
    const int band = draw_caption_band(img, kCaption);
    EXPECT_EQ(band % 24, 0) << width;
    EXPECT_FALSE(ink_at_right_edge(img, band)) << width;
    // Every line's words are drawn: white ink in each line's row band.
    for (int line = 0; line < band / 24; ++line) {
      const cv::Mat row = img(cv::Rect(0, line * 24, width, 24));
      EXPECT_GT(cv::countNonZero(row.reshape(1) > 200), 0) << width << " line " << line;
    }
  }
  cv::Mat wide(240, 1600, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_EQ(draw_caption_band(wide, kCaption), 24);  // one line when it fits
}

TEST(CaptionBand, AWordWiderThanTheFrameIsShrunkToFit) {
  cv::Mat img(120, 90, CV_8UC3, cv::Scalar(90, 90, 90));
  const int band = draw_caption_band(img, "'extraordinarily' wide");
  EXPECT_GT(band, 0);
  EXPECT_FALSE(ink_at_right_edge(img, band));
}

}  // namespace
}  // namespace smartobj::sim::output
