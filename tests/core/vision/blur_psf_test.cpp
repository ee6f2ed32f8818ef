// The blur estimator (blur_psf.hpp) on synthetic blurs of known length and axis: several textures, a
// fine periodic one (a photograph of a brick wall) included, 8 directions, 5-30 px; defocus discs; the
// axial fusion with the prior.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/rng.hpp"
#include "core/vision/blur_cepstrum.hpp"
#include "core/vision/blur_psf.hpp"
#include "core/vision/mobif.hpp"
#include "synthetic_images.hpp"

namespace smartobj::core::vision {
namespace {

using namespace testing;
constexpr double kPi = std::numbers::pi;

// Poster px -> scene px: scale and rotation about the poster's centre, placed at `centre`.
cv::Mat homography(double scale, double angle_deg, cv::Point2d centre, int poster_size) {
  cv::Mat a = cv::getRotationMatrix2D({poster_size / 2.0f, poster_size / 2.0f}, angle_deg, scale);
  a.at<double>(0, 2) += centre.x - poster_size / 2.0;
  a.at<double>(1, 2) += centre.y - poster_size / 2.0;
  cv::Mat h = cv::Mat::eye(3, 3, CV_64F);
  a.copyTo(h(cv::Rect(0, 0, 3, 2)));
  return h;
}

cv::Mat gray_of(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

// The scene blurred by `kernel`, with sensor noise (sigma `noise` grey levels) and 8-bit quantisation.
cv::Mat blurred(const cv::Mat& gray, const cv::Mat& kernel, double noise = 1.0) {
  cv::Mat f, out;
  gray.convertTo(f, CV_32F);
  cv::filter2D(f, f, CV_32F, kernel, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  auto rng = common::Rng::stream(9, "sensor");
  for (int y = 0; y < f.rows; ++y)
    for (int x = 0; x < f.cols; ++x) f.at<float>(y, x) += static_cast<float>(noise * rng.normal());
  f.convertTo(out, CV_8U);
  return out;
}

double axis_error(double a, double b) {
  const double d = std::abs(std::fmod(a - b + 4 * kPi, kPi));
  return std::min(d, kPi - d);
}

struct Texture {
  std::string name;
  cv::Mat gray;
};

std::vector<Texture> textures() {
  cv::Mat scene = background(10, {480, 480});
  paste(scene, poster(11), homography(1.2, 10.0, {240, 240}, 320));
  std::vector<Texture> t{{"poster", gray_of(scene)}};
  // A real photograph of a brick wall, where python3-skimage is installed (.ci/setup.sh installs it).
  const std::string photo = "/usr/lib/python3/dist-packages/skimage/data/brick.png";
  if (std::filesystem::exists(photo)) t.push_back({"brick.png", cv::imread(photo, cv::IMREAD_GRAYSCALE)});
  return t;
}

// Every reading is either right (length within max(1.5 px, 12 %), axis within 8 degrees, 15 at 5 px
// where the cepstral peak is 5 px from the origin) or a clean fallback (confidence 0: no compensation);
// from 15 px on, where compensation matters most, every reading is right. At 5-10 px a wrong reading is
// allowed in at most 3 of the 32 cases (measured: 2, harmonics on the brick photograph; 29 fall back).
TEST(BlurPsf, ReadsLengthAndAxisOfLinearBlurInEveryDirection) {
  int wrong_short = 0, fallback_short = 0;
  for (const auto& tex : textures()) {
    ASSERT_FALSE(tex.gray.empty()) << tex.name;
    EXPECT_DOUBLE_EQ(estimate_psf_map(tex.gray).dominant().length_px, 0.0) << tex.name << " sharp";
    for (double len : {5.0, 10.0, 15.0, 20.0, 30.0})
      for (int d = 0; d < 8; ++d) {
        const double angle = kPi * d / 8 + 0.1;  // off the sampling grid
        const LinearPsf psf = estimate_psf_map(blurred(tex.gray, line_kernel(angle, len))).dominant();
        const double len_tol = std::max(1.5, 0.12 * len), axis_tol = (len < 8 ? 15.0 : 8.0) * kPi / 180;
        const bool right = psf.shape == PsfShape::kLinear && std::abs(psf.length_px - len) <= len_tol &&
                           axis_error(psf.angle_rad, angle) <= axis_tol && psf.confidence > 0;
        const bool fallback = psf.confidence <= 0 && psf.length_px == 0;
        const std::string what = tex.name + ": " + std::to_string(len) + " px at " + std::to_string(angle * 180 / kPi) +
                                 " deg read as " + std::to_string(psf.length_px) + " px at " +
                                 std::to_string(psf.angle_rad * 180 / kPi) + " deg, confidence " + std::to_string(psf.confidence);
        if (len >= 15) {
          EXPECT_TRUE(right) << what;
        } else {
          wrong_short += right || fallback ? 0 : 1;
          fallback_short += fallback ? 1 : 0;
          if (!right && !fallback) std::printf("wrong: %s\n", what.c_str());
        }
      }
  }
  std::printf("5-10 px: %d wrong, %d fallbacks\n", wrong_short, fallback_short);
  EXPECT_LE(wrong_short, 3);
}

// A defocus disc of radius 5 on the poster is read as a disc with its radius; every other reading
// (radii 3 and 8, the brick photograph) is that or a clean fallback, never a motion blur.
TEST(BlurPsf, ReadsADefocusDiscAsIsotropicWithItsRadius) {
  for (const auto& tex : textures())
    for (double radius : {3.0, 5.0, 8.0}) {
      const LinearPsf psf = estimate_psf_map(blurred(tex.gray, disc_kernel(radius))).dominant();
      const bool right = psf.shape == PsfShape::kDisc && std::abs(psf.radius_px() - radius) <= std::max(1.0, 0.15 * radius);
      if (radius == 5.0 && tex.name == "poster") EXPECT_TRUE(right) << tex.name << " radius " << radius << " read as " << psf.radius_px();
      else EXPECT_TRUE(right || psf.confidence <= 0) << tex.name << " radius " << radius << " read as " << psf.length_px;
    }
}

TEST(BlurPsf, FusesThePriorAsAnAxis) {
  cv::Mat scene = background(20, {480, 480});
  paste(scene, poster(21), homography(1.2, 0.0, {240, 240}, 320));
  const cv::Mat img = blurred(gray_of(scene), line_kernel(kPi / 4, 25.0));
  BlurPrior forward, backward;
  forward.angle_rad = kPi / 4;
  backward.angle_rad = kPi / 4 + kPi;
  forward.length_px = backward.length_px = 25.0;
  const LinearPsf a = estimate_psf_map(img, {}, &forward).dominant();
  const LinearPsf b = estimate_psf_map(img, {}, &backward).dominant();
  EXPECT_NEAR(a.length_px, b.length_px, 1e-9);
  EXPECT_LT(axis_error(a.angle_rad, b.angle_rad), 1e-7);
  EXPECT_NEAR(a.length_px, 25.0, 2.0);
  EXPECT_LT(axis_error(a.angle_rad, kPi / 4), 0.1);
}

TEST(BlurPsf, AxialFusionNeitherShrinksNorTurnsAgreeingEstimates) {
  // theta and theta + pi are one axis; near-equal axes on either side of 0 / pi average to 0.
  const LinearPsf est{0.05, 24.0, 0.8, PsfShape::kLinear};
  const LinearPsf prior{kPi - 0.05, 26.0, 0.5, PsfShape::kLinear};
  const LinearPsf f = fuse_axial(est, prior, 0.5);
  EXPECT_NEAR(f.length_px, (0.8 * 24 + 0.5 * 26) / 1.3, 1e-9);
  EXPECT_LT(axis_error(f.angle_rad, 0.0), 0.02);
  // Disagreeing estimates are not averaged (the vector mean of 5.5 px at 15 deg and 25 px at 45 deg
  // would be 10.7 px at 36 deg, wrong for both): the heavier one is kept.
  const LinearPsf weak{15 * kPi / 180, 5.5, 0.2, PsfShape::kLinear};
  const LinearPsf odo{45 * kPi / 180, 25.0, 0.5, PsfShape::kLinear};
  const LinearPsf g = fuse_axial(weak, odo, 0.5);
  EXPECT_DOUBLE_EQ(g.length_px, 25.0);
  EXPECT_DOUBLE_EQ(g.angle_rad, odo.angle_rad);
  // No image reading: the prior alone; no prior: the image alone.
  EXPECT_DOUBLE_EQ(fuse_axial(LinearPsf{}, odo, 0.5).length_px, 25.0);
  EXPECT_DOUBLE_EQ(fuse_axial(weak, LinearPsf{}, 0.5).length_px, 5.5);
}

// The Welch spectrum without per-window images must equal the plain one: each window's flatness test
// from Sobel images of the window (pixels beyond it read from the image around it), its tapered DFT.
TEST(BlurCepstrum, MeanPowerSpectrumEqualsTheWindowByWindowDefinition) {
  cv::Mat scene = background(10, {480, 352});
  paste(scene, poster(11), homography(0.8, 20.0, {200, 180}, 320));
  cv::Mat gray = gray_of(scene), img32;
  gray(cv::Rect(0, 0, 200, 160)).setTo(128);  // flat windows, skipped
  gray.convertTo(img32, CV_32F);
  for (const int stride : {64, 32}) {
    CepstrumConfig c;
    c.stride_px = stride;
    int windows = 0;
    const cv::Mat fast = mean_power_spectrum(img32, c, windows);
    const int n = c.window_px;
    cv::Mat w(n, n, CV_32F);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        w.at<float>(y, x) = static_cast<float>(0.25 * (1 - std::cos(2 * kPi * (x + 0.5) / n)) * (1 - std::cos(2 * kPi * (y + 0.5) / n)));
    cv::Mat sum = cv::Mat::zeros(n, n, CV_32F);
    int expected = 0, skipped = 0;
    const int x0 = ((img32.cols - n) % stride) / 2, y0 = ((img32.rows - n) % stride) / 2;
    for (int y = y0; y + n <= img32.rows; y += stride)
      for (int x = x0; x + n <= img32.cols; x += stride) {
        const cv::Mat roi = img32(cv::Rect(x, y, n, n));
        cv::Mat gx, gy, spec, planes[2];
        cv::Sobel(roi, gx, CV_32F, 1, 0, 1);
        cv::Sobel(roi, gy, CV_32F, 0, 1, 1);
        if (0.25 * (cv::mean(gx.mul(gx))[0] + cv::mean(gy.mul(gy))[0]) < c.min_texture) {
          ++skipped;
          continue;
        }
        cv::Mat tile = roi - cv::mean(roi)[0];
        tile = tile.mul(w);
        cv::dft(tile, spec, cv::DFT_COMPLEX_OUTPUT);
        cv::split(spec, planes);
        sum += planes[0].mul(planes[0]) + planes[1].mul(planes[1]);
        ++expected;
      }
    ASSERT_GT(skipped, 0);
    ASSERT_EQ(windows, expected);
    EXPECT_EQ(cv::norm(fast, sum / expected, cv::NORM_INF), 0.0) << "stride " << stride;
  }
}

// A frame whose blur is below min_compensated_blur_px is only normalised; a longer one is deconvolved.
TEST(MobifCompensation, ASharpFrameIsOnlyNormalised) {
  cv::Mat scene = background(12);
  paste(scene, poster(13), homography(1.0, 0.0, {320, 240}, 320));
  const cv::Mat gray = gray_of(scene);
  const MobifExtractor mobif;
  PsfMap psf = estimate_psf_map(gray, mobif.params().psf);
  double unit = 0;
  const cv::Mat normalised = mobif.compensated(gray, PsfMap{}, unit);
  for (const double length : {0.0, 6.0, 15.0}) {
    for (auto& c : psf.clusters) c = LinearPsf{0.3, length, 1.0, PsfShape::kLinear};
    for (auto& p : psf.patches) p.cluster = 0;
    double scale = 0;
    const cv::Mat out = mobif.compensated(gray, psf, scale);
    if (length < mobif.params().min_compensated_blur_px) {
      EXPECT_EQ(scale, 1.0);
      EXPECT_EQ(cv::norm(out, normalised, cv::NORM_INF), 0.0) << length << " px";
    } else {
      EXPECT_EQ(scale, 0.5);  // above half_res_blur_px
      cv::Mat half;
      cv::resize(normalised, half, out.size(), 0, 0, cv::INTER_AREA);
      EXPECT_GT(cv::norm(out, half, cv::NORM_INF), 1.0) << length << " px";
    }
  }
}

}  // namespace
}  // namespace smartobj::core::vision
