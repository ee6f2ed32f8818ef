// The run directory's pictures: drawings stay lossless PNG, camera frames become JPEG; both decode to the
// picture's size, and the same picture gives the same bytes (runs are byte-identical).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/rng.hpp"
#include "sim/output/picture_encoding.hpp"

namespace smartobj::sim::output {
namespace {

cv::Mat drawing() {
  cv::Mat m(200, 300, CV_8UC3, cv::Scalar(245, 245, 245));
  cv::line(m, {10, 10}, {290, 190}, cv::Scalar(40, 40, 200), 3, cv::LINE_AA);
  cv::circle(m, {150, 100}, 40, cv::Scalar(30, 140, 250), -1, cv::LINE_AA);
  return m;
}

cv::Mat noisy_frame() {
  cv::Mat m(240, 320, CV_8UC3);
  core::common::Rng rng(7);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      for (int c = 0; c < 3; ++c)
        m.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<std::uint8_t>(100 + (x + y) / 4 + rng.normal(0.0, 6.0));
  return m;
}

TEST(PictureEncoding, ADrawingIsALosslessPng) {
  const cv::Mat m = drawing();
  const std::vector<std::uint8_t> png = encode_drawing_png(m);
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');
  EXPECT_EQ(png[2], 'N');
  const cv::Mat back = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_EQ(back.size(), m.size());
  EXPECT_EQ(cv::norm(back, m, cv::NORM_INF), 0.0);
  EXPECT_EQ(encode_drawing_png(m), png);
}

TEST(PictureEncoding, ACameraFrameIsAJpegFarSmallerThanAPngAndCloseToTheFrame) {
  const cv::Mat m = noisy_frame();
  const std::vector<std::uint8_t> jpeg = encode_frame_jpeg(m);
  ASSERT_GE(jpeg.size(), 3u);
  EXPECT_EQ(jpeg[0], 0xFF);
  EXPECT_EQ(jpeg[1], 0xD8);
  EXPECT_LT(jpeg.size() * 3, encode_drawing_png(m).size());
  const cv::Mat back = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  ASSERT_EQ(back.size(), m.size());
  EXPECT_LT(cv::norm(back, m, cv::NORM_L2) / std::sqrt(static_cast<double>(m.total() * 3)), 8.0);
  EXPECT_EQ(encode_frame_jpeg(m), jpeg);
}

TEST(PictureEncoding, AnEmptyPictureIsAnError) {
  EXPECT_THROW(encode_drawing_png(cv::Mat()), std::runtime_error);
  EXPECT_THROW(encode_frame_jpeg(cv::Mat()), std::runtime_error);
}

}  // namespace
}  // namespace smartobj::sim::output
