#pragma once
// The vision module in three calls, for tools and tests that need a verdict rather than the parts:
// describe an image, match an image against a cloud, match two images. Each call is the robot's own
// pipeline with its default settings (make_extractor, build_cloud, Recogniser: ratio test, geometric
// check, early stop), so a verdict here is the one the robot would reach. Bad input throws InputError
// (input_check.hpp).
#include <vector>

#include <opencv2/core.hpp>

#include "core/vision/descriptor_cloud.hpp"
#include "core/vision/features.hpp"
#include "core/vision/input_check.hpp"
#include "core/vision/matcher.hpp"
#include "core/vision/recogniser.hpp"

namespace smartobj::core::vision {

// Features of `image` by `method` (default settings); `mask` empty or CV_8UC1 of the image's size.
FeatureSet describe(const cv::Mat& image, Method method = Method::kMobif, const cv::Mat& mask = cv::Mat());

struct MatchResult {
  FeatureSet features;                          // the query image's
  std::vector<Correspondence> correspondences;  // ratio-test matches the recogniser examined
  // present, centre, box, inliers, confidence; bearing_rad is NaN (no camera intrinsics here).
  Recognition verdict;
};

// `image` against `cloud`, described by the cloud's method; `prior` may be null.
MatchResult match_cloud(const cv::Mat& image, const DescriptorCloud& cloud, const RecogniserConfig& config = {},
                        const BlurPrior* prior = nullptr);

struct ImageMatch : MatchResult {
  // The one-view cloud of the reference image that the query was matched against (the correspondences'
  // `cloud` indices are its entries). Its view depth is 1, so verdict.distance_m is the reference's
  // image scale over the query's (2 = the object looks half as large in the query).
  DescriptorCloud reference;
};

// Is the object of `reference` (the mask's bounding box, or the whole image) in `query`?
ImageMatch match_images(const cv::Mat& reference, const cv::Mat& query, Method method = Method::kMobif,
                        const cv::Mat& reference_mask = cv::Mat(), const RecogniserConfig& config = {});

}  // namespace smartobj::core::vision
