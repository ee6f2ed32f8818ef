// Cloud merge, recogniser geometry and bearing, and MoBIF's blur robustness on small synthetic scenes.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/vision/blur_psf.hpp"
#include "core/vision/cloud_block.hpp"
#include "core/vision/mobif.hpp"
#include "core/vision/opencv_extractors.hpp"
#include "core/vision/recogniser.hpp"
#include "tests/core/vision/synthetic_images.hpp"

namespace smartobj::core::vision {
namespace {

using testing::background;
using testing::motion_blur;
using testing::paste;
using testing::poster;

ports::CameraIntrinsics intrinsics() {
  ports::CameraIntrinsics k;
  k.fx = k.fy = 525;
  k.cx = 319.5;
  k.cy = 239.5;
  k.width = 640;
  k.height = 480;
  return k;
}

// Object px -> scene px: scale, rotation about the poster centre, mild perspective, then translation.
cv::Mat homography(double scale, double angle_deg, cv::Point2d centre, int poster_size) {
  const double a = angle_deg * std::numbers::pi / 180, c = std::cos(a) * scale, s = std::sin(a) * scale;
  const double h = poster_size / 2.0;
  cv::Mat t1 = (cv::Mat_<double>(3, 3) << 1, 0, -h, 0, 1, -h, 0, 0, 1);
  cv::Mat r = (cv::Mat_<double>(3, 3) << c, -s, 0, s, c, 0, 0.0004, 0, 1);
  cv::Mat t2 = (cv::Mat_<double>(3, 3) << 1, 0, centre.x, 0, 1, centre.y, 0, 0, 1);
  return t2 * r * t1;
}

cv::Point2d apply(const cv::Mat& H, cv::Point2d p) {
  cv::Mat v = H * (cv::Mat_<double>(3, 1) << p.x, p.y, 1);
  return {v.at<double>(0) / v.at<double>(2), v.at<double>(1) / v.at<double>(2)};
}

DescriptorCloud cloud_of(std::uint64_t seed, const FeatureExtractor& ex) {
  std::vector<ReferenceView> views;
  views.push_back({poster(seed), cv::Mat(), 1.0, 0.0});
  cv::Mat half;
  cv::resize(poster(seed), half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  views.push_back({half, cv::Mat(), 2.0, 0.0});
  return build_cloud(views, ex);
}

TEST(DescriptorCloud, MergeDropsDuplicatesAndKeepsDistinctDescriptors) {
  SiftExtractor ex;
  const cv::Mat a = poster(1), b = poster(2);
  const FeatureSet fa = ex.extract(a, cv::Mat(), nullptr), fb = ex.extract(b, cv::Mat(), nullptr);
  DescriptorCloud cloud;
  cloud.method = Method::kSift;
  merge_view(cloud, fa, a.size(), cv::Mat(), 1.0, 0);
  const std::size_t n = cloud.size();
  ASSERT_GT(n, 30u);
  merge_view(cloud, fa, a.size(), cv::Mat(), 1.0, 1);  // the same view again: all duplicates
  EXPECT_EQ(cloud.size(), n);
  int supported = 0;
  for (const auto& e : cloud.entries) supported += e.support >= 2 ? 1 : 0;
  EXPECT_GE(supported, static_cast<int>(n * 9 / 10));
  merge_view(cloud, fb, b.size(), cv::Mat(), 1.0, 2);  // another poster: mostly new
  EXPECT_GT(cloud.size(), n + (cloud.size() - n) / 2);
  EXPECT_GT(cloud.size() - n, 30u);
}

TEST(DescriptorCloud, BudgetKeepsTheMostSupportedEntries) {
  SiftExtractor ex;
  DescriptorCloud cloud = cloud_of(3, ex);
  const std::size_t budget = 20 * block_size(Method::kSift);
  apply_budget(cloud, budget);
  EXPECT_EQ(cloud.size(), 20u);
  for (std::size_t i = 1; i < cloud.size(); ++i) EXPECT_GE(cloud.entries[i - 1].support, cloud.entries[i].support);
}

TEST(Recogniser, FindsPastedObjectAndItsBearing) {
  SiftExtractor ex;
  const DescriptorCloud cloud = cloud_of(4, ex);
  cv::Mat scene = background(5);
  const cv::Mat H = homography(0.7, 20.0, {420, 200}, 320);
  paste(scene, poster(4), H);
  const cv::Point2d truth = apply(H, {160, 160});
  const Recogniser rec(cloud);
  const Recognition r = rec.recognise(ex.extract(scene, cv::Mat(), nullptr), intrinsics());
  ASSERT_TRUE(r.present);
  EXPECT_NEAR(r.centre.x, truth.x, 8.0);
  EXPECT_NEAR(r.centre.y, truth.y, 8.0);
  const double expected_bearing = std::atan2(-(truth.x - 319.5) / 525.0, 1.0);
  EXPECT_NEAR(r.bearing_rad, expected_bearing, 0.02);
  EXPECT_LT(r.bearing_rad, 0.0);  // right of the axis is negative
  EXPECT_NEAR(r.box.width, 0.7 * 320, 0.25 * 0.7 * 320);
  EXPECT_NEAR(r.distance_m, 1.0 / 0.7, 0.3);
  EXPECT_GT(r.confidence, 0.5);
}

TEST(Recogniser, RejectsAnotherObjectAndWorksOnAPartialCloud) {
  SiftExtractor ex;
  const DescriptorCloud cloud = cloud_of(6, ex);
  cv::Mat other = background(7);
  paste(other, poster(8), homography(0.8, -10.0, {300, 240}, 320));
  EXPECT_FALSE(Recogniser(cloud).recognise(ex.extract(other, cv::Mat(), nullptr), intrinsics()).present);

  // Half the blocks lost on the radio.
  auto blocks = cloud_to_blocks(cloud);
  std::vector<Block> arrived;
  for (std::size_t i = 0; i < blocks.size(); i += 2) arrived.push_back(blocks[i]);
  const DescriptorCloud partial = cloud_from_blocks(arrived).cloud;
  cv::Mat scene = background(9);
  paste(scene, poster(6), homography(0.6, 5.0, {250, 260}, 320));
  EXPECT_TRUE(Recogniser(partial).recognise(ex.extract(scene, cv::Mat(), nullptr), intrinsics()).present);
}

TEST(BlurPsf, EstimatesDirectionAndLengthOfALinearBlur) {
  cv::Mat scene = background(10);
  paste(scene, poster(11), homography(1.4, 0.0, {320, 240}, 320));
  cv::Mat gray;
  cv::cvtColor(motion_blur(scene, 20.0, 0.5), gray, cv::COLOR_BGR2GRAY);
  const LinearPsf psf = estimate_psf_map(gray).dominant();
  EXPECT_NEAR(psf.length_px, 20.0, 4.0);
  EXPECT_NEAR(psf.angle_rad, 0.5, 0.15);
}

TEST(BlurPsf, OdometryPriorOfAYawRotationIsHorizontal) {
  const BlurPrior p = blur_prior_from_motion(intrinsics(), 0.03, 1.0);  // 1 rad/s over 30 ms
  EXPECT_NEAR(p.length_px, 525 * 0.03, 0.1);
  EXPECT_NEAR(p.angle_rad, 0.0, 1e-6);
  const cv::Vec2f corner = p.at(0, 0);
  EXPECT_GT(corner[0], p.length_px);  // longer towards the image border
}

TEST(Mobif, BlurredCopyStillMatches) {
  MobifExtractor ex;
  const DescriptorCloud cloud = cloud_of(12, ex);
  cv::Mat scene = background(13);
  const cv::Mat H = homography(0.8, 0.0, {320, 240}, 320);
  paste(scene, poster(12), H);
  const cv::Mat blurred = motion_blur(scene, 18.0, 0.0);
  const Recognition r = Recogniser(cloud).recognise(ex.extract(blurred, cv::Mat(), nullptr), intrinsics());
  ASSERT_TRUE(r.present);
  const cv::Point2d truth = apply(H, {160, 160});
  EXPECT_NEAR(r.centre.x, truth.x, 15.0);
  EXPECT_NEAR(r.centre.y, truth.y, 15.0);
}

}  // namespace
}  // namespace smartobj::core::vision
