#include "sim/cosim/mission_frames.hpp"

#include <gtest/gtest.h>

namespace smartobj::sim::cosim {
namespace {

// The caption of a refine frame as MissionFrames writes it, long enough to overrun a 320 px frame's line.
const std::string kCaption = "t=812.35 s  mote 12 'biscuit box' (refine): 37 inliers of 64, 1.84 m, bearing -17.6 deg";

TEST(DrawRecognition, CaptionWrapsInsideANarrowFrame) {
  const cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(128));
  core::vision::Recognition r;
  r.present = true;
  r.box = {100, 100, 60, 50};
  const cv::Mat img = draw_recognition(frame, r, kCaption);
  ASSERT_EQ(img.size(), frame.size());
  // Two or more caption lines: the black band is taller than one line's 24 rows, and nothing of the caption
  // touches the right-hand edge, where a cut-off caption would run out of the frame.
  EXPECT_EQ(img.at<cv::Vec3b>(30, 2), cv::Vec3b(0, 0, 0));
  for (int y = 0; y < 48; ++y)
    for (int x = img.cols - 3; x < img.cols; ++x) EXPECT_EQ(img.at<cv::Vec3b>(y, x), cv::Vec3b(0, 0, 0)) << x << "," << y;
}

}  // namespace
}  // namespace smartobj::sim::cosim
