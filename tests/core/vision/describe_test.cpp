// The public API (describe.hpp) on synthetic images: it gives the extractors' features, recognises a
// poster moved inside a cluttered scene, rejects noise, and refuses bad input with the check's message.
#include <gtest/gtest.h>

#include "core/vision/describe.hpp"
#include "core/vision/mobif.hpp"
#include "tests/core/vision/synthetic_images.hpp"

namespace smartobj::core::vision {
namespace {

using testing::background;
using testing::poster;

// The poster (320 px) pasted into a cluttered 640 x 480 scene with its top-left corner at `at`.
cv::Mat scene_with_poster(std::uint64_t seed, cv::Point at) {
  cv::Mat scene = background(seed + 100);
  poster(seed).copyTo(scene(cv::Rect(at, cv::Size(320, 320))));
  return scene;
}

cv::Mat noise() {
  cv::Mat img(480, 640, CV_8UC3);
  cv::RNG rng(11);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  return img;
}

TEST(Describe, GivesTheExtractorsFeatures) {
  const cv::Mat img = poster(1);
  cv::Mat mask = cv::Mat::zeros(img.size(), CV_8UC1);
  mask(cv::Rect(40, 40, 200, 200)).setTo(255);
  for (Method m : {Method::kMobif, Method::kSift, Method::kOrb}) {
    const FeatureSet a = describe(img, m, mask), b = make_extractor(m)->extract(img, mask);
    EXPECT_EQ(a.method, m);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_GT(a.size(), 0u);
    EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_INF), 0.0);
  }
}

TEST(Describe, MatchImagesRecognisesAShiftedCopyAndNotNoise) {
  const cv::Mat reference = scene_with_poster(2, {60, 40});
  cv::Mat mask = cv::Mat::zeros(reference.size(), CV_8UC1);
  mask(cv::Rect(60, 40, 320, 320)).setTo(255);
  // The same poster 200 px right and 100 px down, over another part of the clutter.
  const cv::Mat query = scene_with_poster(2, {260, 140});
  for (Method m : {Method::kMobif, Method::kSift}) {
    SCOPED_TRACE(std::string(method_name(m)));
    const ImageMatch hit = match_images(reference, query, m, mask);
    EXPECT_TRUE(hit.verdict.present);
    EXPECT_NEAR(hit.verdict.centre.x, 260 + 160, 8.0);
    EXPECT_NEAR(hit.verdict.centre.y, 140 + 160, 8.0);
    EXPECT_NEAR(hit.verdict.distance_m, 1.0, 0.1);  // same scale as the reference
    EXPECT_GE(hit.verdict.inliers, RecogniserConfig{}.geometry.min_inliers);
    EXPECT_EQ(hit.verdict.correspondences, static_cast<int>(hit.correspondences.size()));
    for (const Correspondence& c : hit.correspondences) {
      EXPECT_LT(static_cast<std::size_t>(c.query), hit.features.size());
      EXPECT_LT(static_cast<std::size_t>(c.cloud), hit.reference.size());
    }
    const ImageMatch miss = match_images(reference, noise(), m, mask);
    EXPECT_FALSE(miss.verdict.present);
    EXPECT_EQ(miss.verdict.correspondences, static_cast<int>(miss.correspondences.size()));
  }
}

TEST(Describe, MatchCloudGivesTheRecognisersVerdict) {
  const MobifExtractor ex;
  const DescriptorCloud cloud = build_cloud({{poster(3), cv::Mat(), 1.0, 0.0}}, ex);
  const cv::Mat scene = scene_with_poster(3, {200, 100});
  const MatchResult hit = match_cloud(scene, cloud);
  EXPECT_TRUE(hit.verdict.present);
  EXPECT_NEAR(hit.verdict.centre.x, 360, 8.0);
  EXPECT_NEAR(hit.verdict.centre.y, 260, 8.0);
  const Recognition direct = Recogniser(cloud).recognise(ex.extract(scene), ports::CameraIntrinsics{});
  EXPECT_EQ(hit.verdict.present, direct.present);
  EXPECT_EQ(hit.verdict.inliers, direct.inliers);
  EXPECT_EQ(hit.verdict.correspondences, direct.correspondences);
  EXPECT_EQ(hit.verdict.centre, direct.centre);
  EXPECT_FALSE(match_cloud(noise(), cloud).verdict.present);
}

TEST(Describe, RefusesBadInputWithTheChecksMessage) {
  const cv::Mat img = poster(4);
  try {
    match_images(img, cv::Mat(480, 640, CV_16UC1, cv::Scalar(0)));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "image: expected CV_8UC1 (grey), CV_8UC3 (BGR) or CV_8UC4 (BGRA), got CV_16UC1 (convert to 8 bits "
                 "first: only the caller knows the bits in use)");
  }
  EXPECT_THROW(describe(img, Method::kSift, cv::Mat(10, 10, CV_8UC1)), InputError);
  EXPECT_THROW(match_images(img, img, Method::kMobif, cv::Mat(10, 10, CV_8UC1)), InputError);
  // Too small is no error: nothing to match, not present.
  EXPECT_FALSE(match_images(img, cv::Mat(3, 3, CV_8UC1, cv::Scalar(5))).verdict.present);
}

}  // namespace
}  // namespace smartobj::core::vision
