// MoBIF's feature budget (mobif.hpp): in proportion to the image's area, shared over a spatial grid so
// that a cluttered region cannot take it all; reference views normalised without clipping.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/vision/mobif.hpp"
#include "synthetic_images.hpp"

namespace smartobj::core::vision {
namespace {

TEST(FeatureBudget, ScalesWithTheImageArea) {
  EXPECT_EQ(feature_budget({640, 480}, 500), 500);
  EXPECT_EQ(feature_budget({1280, 960}, 500), 2000);
  EXPECT_EQ(feature_budget({320, 240}, 500), 125);
  EXPECT_EQ(feature_budget({8, 8}, 500), 1);
}

TEST(FeatureBudget, ClutterInOneCornerDoesNotTakeTheWholeBudget) {
  // 400 strong responses in the top-left cell, 40 weaker ones on an object at the bottom right.
  std::vector<cv::KeyPoint> kps;
  for (int i = 0; i < 400; ++i) kps.emplace_back(cv::Point2f(10.0f + i % 20, 10.0f + i / 20), 4.0f, -1.0f, 1.0f + i * 0.01f);
  for (int i = 0; i < 40; ++i) kps.emplace_back(cv::Point2f(600.0f - i, 450.0f), 4.0f, -1.0f, 0.5f);
  const auto keep = spread_selection(kps, {640, 480}, 160, 4);
  ASSERT_EQ(keep.size(), 160u);
  int on_object = 0;
  for (std::size_t i : keep) on_object += i >= 400 ? 1 : 0;
  EXPECT_EQ(on_object, 10);  // its cell's share, 160 / 16
  // Without the grid, the strongest first: the object gets nothing.
  int plain = 0;
  for (std::size_t i : spread_selection(kps, {640, 480}, 160, 1)) plain += i >= 400 ? 1 : 0;
  EXPECT_EQ(plain, 0);
  // Strongest first in the output, and the whole set when it fits in the budget.
  for (std::size_t k = 1; k < keep.size(); ++k) EXPECT_GE(kps[keep[k - 1]].response, kps[keep[k]].response);
  EXPECT_EQ(spread_selection(kps, {640, 480}, 1000, 4).size(), kps.size());
}

TEST(ReferenceNormalisation, StretchesADimObjectWithoutClippingIt) {
  // A small object (a quarter of the view) on flat grey, in dim light.
  cv::Mat view(480, 640, CV_8UC1, cv::Scalar(40));
  cv::Mat obj;
  cv::cvtColor(testing::poster(5, 160), obj, cv::COLOR_BGR2GRAY);
  cv::Mat dim;
  obj.convertTo(dim, CV_8U, 0.25, 10);
  dim.copyTo(view(cv::Rect(240, 160, 160, 160)));
  cv::Mat mask = cv::Mat::zeros(view.size(), CV_8UC1);
  mask(cv::Rect(240, 160, 160, 160)).setTo(255);
  const cv::Mat out = normalise_reference(view, mask, 50.0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(out, &lo, &hi, nullptr, nullptr, mask);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 255.0);
  cv::Scalar m0, s0, m1, s1;
  cv::meanStdDev(view, m0, s0, mask);
  cv::meanStdDev(out, m1, s1, mask);
  EXPECT_GT(s1[0], 2.5 * s0[0]);  // the object's contrast is restored (to 50 or to the 0..255 range)
  // A well-exposed view (an object of stripes 30 and 220, spread 95) is left as it is.
  cv::Mat lit(480, 640, CV_8UC1, cv::Scalar(128));
  for (int x = 240; x < 400; x += 16) lit(cv::Rect(x, 160, 8, 160)).setTo(30);
  for (int x = 248; x < 400; x += 16) lit(cv::Rect(x, 160, 8, 160)).setTo(220);
  cv::Mat lit32;
  lit.convertTo(lit32, CV_32F);
  EXPECT_EQ(cv::norm(normalise_reference(lit, mask, 50.0), lit32, cv::NORM_INF), 0.0);
  // More features from the dim view once normalised, as the frames' normalisation gives a dim frame.
  MobifExtractor ex;
  MobifConfig raw;
  raw.normalise_contrast = false;
  const auto normalised = ex.extract_reference(view, mask);
  const auto plain = MobifExtractor(raw).extract_reference(view, mask);
  EXPECT_GT(normalised.front().size(), 2 * plain.front().size());
}

}  // namespace
}  // namespace smartobj::core::vision
