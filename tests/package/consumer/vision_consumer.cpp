// Matches a textured image against a shifted copy of itself through the installed vision library.
#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/vision/describe.hpp"

int main() {
  cv::Mat reference(240, 320, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::RNG rng(5);
  for (int i = 0; i < 60; ++i) {
    const cv::Point a(rng.uniform(0, 320), rng.uniform(0, 240));
    const cv::Point b(rng.uniform(0, 320), rng.uniform(0, 240));
    cv::rectangle(reference, a, b, cv::Scalar(rng.uniform(0, 255), rng.uniform(0, 255), rng.uniform(0, 255)), 2);
    cv::circle(reference, b, rng.uniform(3, 25), cv::Scalar(rng.uniform(0, 255), 0, rng.uniform(0, 255)), -1);
  }
  cv::Mat query(300, 400, CV_8UC3, cv::Scalar(90, 90, 90));
  reference.copyTo(query(cv::Rect(50, 40, 320, 240)));
  const auto match = smartobj::core::vision::match_images(reference, query);
  std::printf("present=%d inliers=%d\n", match.verdict.present ? 1 : 0, match.verdict.inliers);
  return match.verdict.present ? 0 : 1;
}
