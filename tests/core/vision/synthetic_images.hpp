#pragma once
// Small deterministic test images: a textured poster, a cluttered background, and a motion blur made
// by averaging shifted copies (what a camera integrating over the exposure does).
#include <cstdint>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/rng.hpp"

namespace smartobj::core::vision::testing {

inline cv::Mat poster(std::uint64_t seed, int size = 320) {
  auto rng = common::Rng::stream(seed, "poster");
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(200, 200, 200));
  auto pt = [&] { return cv::Point(static_cast<int>(rng.uniform(0, size)), static_cast<int>(rng.uniform(0, size))); };
  auto colour = [&] {
    return cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255));
  };
  for (int i = 0; i < 60; ++i) {
    const int kind = static_cast<int>(rng.uniform_int(3));
    if (kind == 0) cv::circle(img, pt(), static_cast<int>(rng.uniform(4, size / 8.0)), colour(), cv::FILLED, cv::LINE_AA);
    else if (kind == 1) cv::rectangle(img, pt(), pt(), colour(), cv::FILLED, cv::LINE_AA);
    else cv::line(img, pt(), pt(), colour(), static_cast<int>(rng.uniform(2, 8)), cv::LINE_AA);
  }
  return img;
}

inline cv::Mat background(std::uint64_t seed, cv::Size size = {640, 480}) {
  auto rng = common::Rng::stream(seed, "background");
  cv::Mat img(size, CV_8UC3, cv::Scalar(90, 100, 110));
  for (int i = 0; i < 80; ++i) {
    cv::Point c(static_cast<int>(rng.uniform(0, size.width)), static_cast<int>(rng.uniform(0, size.height)));
    cv::ellipse(img, c, cv::Size(static_cast<int>(rng.uniform(5, 60)), static_cast<int>(rng.uniform(5, 60))),
                rng.uniform(0, 180), 0, 360, cv::Scalar(rng.uniform(40, 160), rng.uniform(40, 160), rng.uniform(40, 160)),
                cv::FILLED, cv::LINE_AA);
  }
  return img;
}

// Pastes `object` into `scene` through homography H (object px -> scene px).
inline void paste(cv::Mat& scene, const cv::Mat& object, const cv::Mat& H) {
  cv::Mat warped, mask;
  cv::warpPerspective(object, warped, H, scene.size(), cv::INTER_LINEAR);
  cv::warpPerspective(cv::Mat(object.size(), CV_8U, cv::Scalar(255)), mask, H, scene.size(), cv::INTER_NEAREST);
  warped.copyTo(scene, mask);
}

// Linear motion blur of `length` px along `angle` (rad): the mean of shifted copies.
inline cv::Mat motion_blur(const cv::Mat& img, double length, double angle) {
  const int n = std::max(2, static_cast<int>(std::ceil(length)) + 1);
  cv::Mat acc = cv::Mat::zeros(img.size(), CV_32FC(img.channels()));
  for (int i = 0; i < n; ++i) {
    const double t = -length / 2 + length * i / (n - 1);
    cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, t * std::cos(angle), 0, 1, t * std::sin(angle));
    cv::Mat s;
    cv::warpAffine(img, s, m, img.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::accumulate(s, acc);
  }
  cv::Mat out;
  acc.convertTo(out, img.type(), 1.0 / n);
  return out;
}

}  // namespace smartobj::core::vision::testing
