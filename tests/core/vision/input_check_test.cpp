// The extractors' one input check: every bad image or mask is refused with its exact message by every
// method, images too small for a keypoint give empty sets, and valid input gives what the unchecked
// OpenCV pipeline gives, bit for bit.
#include <string>

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

#include "core/vision/blur_psf.hpp"
#include "core/vision/descriptor_cloud.hpp"
#include "core/vision/input_check.hpp"
#include "core/vision/mobif.hpp"
#include "core/vision/opencv_extractors.hpp"
#include "tests/core/vision/synthetic_images.hpp"

namespace smartobj::core::vision {
namespace {

using testing::motion_blur;
using testing::poster;

constexpr Method kMethods[] = {Method::kMobif, Method::kSift, Method::kOrb, Method::kAkaze};

// The InputError message `f` throws, or "" if it throws nothing (any other exception fails the test).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_identical(const FeatureSet& a, const FeatureSet& b) {
  ASSERT_EQ(a.method, b.method);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.keypoints[i].pt, b.keypoints[i].pt);
    EXPECT_EQ(a.keypoints[i].size, b.keypoints[i].size);
    EXPECT_EQ(a.keypoints[i].angle, b.keypoints[i].angle);
    EXPECT_EQ(a.keypoints[i].response, b.keypoints[i].response);
  }
  ASSERT_EQ(a.descriptors.size(), b.descriptors.size());
  ASSERT_EQ(a.descriptors.type(), b.descriptors.type());
  EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_INF), 0.0);
}

TEST(InputCheck, IsAnInvalidArgument) {
  static_assert(std::is_base_of_v<std::invalid_argument, InputError>);
  EXPECT_EQ(type_name(CV_8UC3), "CV_8UC3");
  EXPECT_EQ(type_name(CV_16UC1), "CV_16UC1");
  EXPECT_EQ(type_name(CV_32FC4), "CV_32FC4");
}

TEST(InputCheck, MaskOfAnotherSizeIsRefusedByEveryExtractor) {
  const cv::Mat image(480, 640, CV_8UC3, cv::Scalar(100, 120, 140));
  const cv::Mat mask(240, 320, CV_8UC1, cv::Scalar(255));
  for (Method m : kMethods) {
    SCOPED_TRACE(std::string(method_name(m)));
    const auto ex = make_extractor(m);
    EXPECT_EQ(input_error([&] { ex->extract(image, mask); }), "mask: expected CV_8UC1 of 640x480, got 320x240");
    EXPECT_EQ(input_error([&] { ex->extract_reference(image, mask); }),
              "mask: expected CV_8UC1 of 640x480, got 320x240");
    // The transposed size is another size, not a rotation to be guessed.
    EXPECT_EQ(input_error([&] { ex->extract(image, cv::Mat(640, 480, CV_8UC1, cv::Scalar(1))); }),
              "mask: expected CV_8UC1 of 640x480, got 480x640");
  }
}

TEST(InputCheck, MaskOfAnotherTypeIsRefusedByEveryExtractor) {
  const cv::Mat image(480, 640, CV_8UC1, cv::Scalar(100));
  for (Method m : kMethods) {
    SCOPED_TRACE(std::string(method_name(m)));
    const auto ex = make_extractor(m);
    EXPECT_EQ(input_error([&] { ex->extract(image, cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(255))); }),
              "mask: expected CV_8UC1 of 640x480, got CV_8UC3");
    EXPECT_EQ(input_error([&] { ex->extract(image, cv::Mat(48, 64, CV_32FC1, cv::Scalar(1))); }),
              "mask: expected CV_8UC1 of 640x480, got CV_32FC1 of 64x48");
  }
}

TEST(InputCheck, SixteenBitFloatAndTwoChannelImagesAreRefusedByEveryExtractor) {
  const std::string accepted = "image: expected CV_8UC1 (grey), CV_8UC3 (BGR) or CV_8UC4 (BGRA), got ";
  const std::string convert = " (convert to 8 bits first: only the caller knows the bits in use)";
  for (Method m : kMethods) {
    SCOPED_TRACE(std::string(method_name(m)));
    const auto ex = make_extractor(m);
    EXPECT_EQ(input_error([&] { ex->extract(cv::Mat(480, 640, CV_16UC1, cv::Scalar(1000))); }),
              accepted + "CV_16UC1" + convert);
    EXPECT_EQ(input_error([&] { ex->extract(cv::Mat(480, 640, CV_16UC3, cv::Scalar::all(1000))); }),
              accepted + "CV_16UC3" + convert);
    EXPECT_EQ(input_error([&] { ex->extract_reference(cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.5)), cv::Mat()); }),
              accepted + "CV_32FC1" + convert);
    EXPECT_EQ(input_error([&] { ex->extract(cv::Mat(480, 640, CV_8UC2, cv::Scalar::all(9))); }), accepted + "CV_8UC2");
  }
  EXPECT_EQ(input_error([] { to_gray(cv::Mat(4, 4, CV_16UC1)); }), accepted + "CV_16UC1" + convert);
}

TEST(InputCheck, BgraGivesTheFeaturesOfBgr) {
  const cv::Mat bgr = poster(3);
  cv::Mat bgra;
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  for (Method m : kMethods) {
    SCOPED_TRACE(std::string(method_name(m)));
    const auto ex = make_extractor(m);
    const FeatureSet a = ex->extract(bgr), b = ex->extract(bgra);
    EXPECT_GT(a.size(), 20u);
    expect_identical(a, b);
  }
}

TEST(InputCheck, ImagesTooSmallForAKeypointGiveEmptySets) {
  const cv::Mat textured = poster(4);
  const std::vector<cv::Mat> tiny = {cv::Mat(), cv::Mat(1, 1, CV_8UC1, cv::Scalar(7)), cv::Mat(1, 1, CV_8UC3),
                                     textured(cv::Rect(100, 100, kMinImageSide - 1, kMinImageSide - 1)).clone(),
                                     textured(cv::Rect(0, 100, 320, 1)).clone(),
                                     textured(cv::Rect(100, 0, kMinImageSide - 1, 320)).clone()};
  for (Method m : kMethods) {
    SCOPED_TRACE(std::string(method_name(m)));
    const auto ex = make_extractor(m);
    for (const cv::Mat& img : tiny) {
      SCOPED_TRACE(std::to_string(img.cols) + "x" + std::to_string(img.rows));
      const FeatureSet fs = ex->extract(img, cv::Mat(img.size(), CV_8UC1, cv::Scalar(255)));
      EXPECT_EQ(fs.method, m);
      EXPECT_EQ(fs.size(), 0u);
      EXPECT_EQ(fs.descriptors.rows, 0);
      EXPECT_EQ(fs.descriptors.cols, method_descriptor_bytes(m));
      const std::vector<FeatureSet> ref = ex->extract_reference(img, cv::Mat());
      ASSERT_EQ(ref.size(), 1u);
      EXPECT_EQ(ref[0].size(), 0u);
      // Too small is not an excuse for a bad mask.
      EXPECT_EQ(input_error([&] { ex->extract(img, cv::Mat(2, 3, CV_8UC1)); }),
                "mask: expected CV_8UC1 of " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                    ", got 3x2");
    }
    // The smallest accepted size runs the whole pipeline without throwing.
    EXPECT_NO_THROW(ex->extract(textured(cv::Rect(100, 100, kMinImageSide, kMinImageSide)).clone()));
    EXPECT_NO_THROW(ex->extract_reference(textured(cv::Rect(100, 100, kMinImageSide, kMinImageSide)).clone(), cv::Mat()));
  }
}

TEST(InputCheck, BuildCloudRefusesAViewWithABadMask) {
  const std::vector<ReferenceView> views = {{poster(5), cv::Mat(160, 160, CV_8UC1, cv::Scalar(255)), 1.0, 0.0}};
  EXPECT_EQ(input_error([&] { build_cloud(views, SiftExtractor()); }), "mask: expected CV_8UC1 of 320x320, got 160x160");
}

TEST(InputCheck, BuildCloudReportsAViewWithFewFeatures) {
  // A dim, almost flat view (a reference shot in the dark): few or no features, and no exception.
  cv::Mat dim(320, 320, CV_8UC3, cv::Scalar::all(20));
  cv::circle(dim, {160, 160}, 40, cv::Scalar::all(24), cv::FILLED);
  const std::vector<ReferenceView> views = {{poster(6), cv::Mat(), 1.0, 0.0}, {dim, cv::Mat(), 1.0, 0.5}};
  for (Method m : {Method::kMobif, Method::kSift}) {
    SCOPED_TRACE(std::string(method_name(m)));
    std::vector<ReferenceViewReport> report;
    const DescriptorCloud cloud = build_cloud(views, *make_extractor(m), {}, &report);
    ASSERT_EQ(report.size(), 2u);
    EXPECT_FALSE(report[0].sparse());
    EXPECT_GT(report[0].features, kFewReferenceFeatures);
    EXPECT_GT(report[0].entries, 0u);
    EXPECT_TRUE(report[1].sparse());
    EXPECT_LT(report[1].features, kFewReferenceFeatures);
    EXPECT_EQ(report[0].entries + report[1].entries, cloud.size());  // no budget: every entry is counted
  }
}

// What the extractors computed before the check existed, spelled out with OpenCV.
FeatureSet unchecked_opencv(Method m, const cv::Mat& gray, const cv::Mat& mask) {
  FeatureSet fs;
  fs.method = m;
  cv::Mat desc;
  if (m == Method::kSift) cv::SIFT::create(0)->detectAndCompute(gray, mask, fs.keypoints, desc);
  if (m == Method::kOrb) cv::ORB::create(1000)->detectAndCompute(gray, mask, fs.keypoints, desc);
  if (m == Method::kAkaze) cv::AKAZE::create()->detectAndCompute(gray, mask, fs.keypoints, desc);
  fs.descriptors = m == Method::kSift ? sift_descriptors_to_u8(desc) : desc;
  return fs;
}

FeatureSet unchecked_mobif(const MobifExtractor& ex, const cv::Mat& gray, const cv::Mat& mask) {
  const PsfMap psf = estimate_psf_map(gray, ex.params().psf, nullptr);
  double scale = 1.0;
  cv::Mat img8, m;
  ex.compensated(gray, psf, scale).convertTo(img8, CV_8U);
  if (!mask.empty()) cv::resize(mask, m, img8.size(), 0, 0, cv::INTER_NEAREST);
  FeatureSet fs;
  fs.method = Method::kMobif;
  cv::Mat all, desc;
  std::vector<cv::KeyPoint> kps;
  const int budget = feature_budget(gray.size(), ex.params().max_features);
  cv::SIFT::create(budget * ex.params().candidate_factor, 3, ex.params().contrast_threshold)
      ->detectAndCompute(img8, m, kps, all);
  for (std::size_t i : spread_selection(kps, img8.size(), budget, ex.params().spatial_grid)) {
    fs.keypoints.push_back(kps[i]);
    desc.push_back(all.row(static_cast<int>(i)));
  }
  fs.descriptors = sift_descriptors_to_u8(desc);
  for (auto& kp : fs.keypoints) {
    kp.pt *= 1.0 / scale;
    kp.size /= static_cast<float>(scale);
  }
  return fs;
}

TEST(InputCheck, ValidInputGivesTheUncheckedFeaturesBitForBit) {
  cv::Mat scene(480, 640, CV_8UC3, cv::Scalar(90, 100, 110));
  poster(7).copyTo(scene(cv::Rect(150, 80, 320, 320)));
  cv::Mat mask = cv::Mat::zeros(scene.size(), CV_8UC1);
  mask(cv::Rect(120, 60, 400, 380)).setTo(255);
  // Sharp (full resolution) and blurred by 20 px (MoBIF at half resolution, mask resized inside).
  const MobifExtractor mobif;
  for (const double blur_px : {0.0, 20.0}) {
    const cv::Mat img = blur_px > 0 ? motion_blur(scene, blur_px, 0.3) : scene;
    cv::Mat gray;
    cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY);
    double scale = 1.0;
    mobif.compensated(gray, estimate_psf_map(gray, mobif.params().psf), scale);
    EXPECT_EQ(scale, blur_px > 0 ? 0.5 : 1.0);
    for (const cv::Mat& msk : {cv::Mat(), mask}) {
      const FeatureSet checked = mobif.extract(img, msk);
      EXPECT_GT(checked.size(), 20u);
      expect_identical(checked, unchecked_mobif(mobif, gray, msk));
      for (Method m : {Method::kSift, Method::kOrb, Method::kAkaze}) {
        SCOPED_TRACE(std::string(method_name(m)));
        expect_identical(make_extractor(m)->extract(img, msk), unchecked_opencv(m, gray, msk));
      }
    }
  }
}

}  // namespace
}  // namespace smartobj::core::vision
