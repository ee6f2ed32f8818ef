#include "core/vision/mobif.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/vision/opencv_extractors.hpp"

namespace smartobj::core::vision {
namespace {

cv::Mat normalise_contrast(const cv::Mat& gray, const cv::Mat& mask, double target_std) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(gray, mean, stddev, mask);
  cv::Mat out;
  const double g = target_std / std::max(stddev[0], 1.0);
  // Only amplify: a well-exposed frame is left alone, so the reference views are not distorted.
  if (g <= 1.0) {
    gray.convertTo(out, CV_32F);
    return out;
  }
  gray.convertTo(out, CV_32F, g, 128.0 - g * mean[0]);
  return out;
}

cv::Mat wiener_deconvolve(const cv::Mat& img, const cv::Mat& kernel, double nsr) {
  const int m = cv::getOptimalDFTSize(img.rows + kernel.rows);
  const int n = cv::getOptimalDFTSize(img.cols + kernel.cols);
  cv::Mat padded;
  cv::copyMakeBorder(img, padded, 0, m - img.rows, 0, n - img.cols, cv::BORDER_REFLECT);
  cv::Mat k = cv::Mat::zeros(m, n, CV_32F);
  const int kr = kernel.rows / 2, kc = kernel.cols / 2;
  for (int i = 0; i < kernel.rows; ++i)
    for (int j = 0; j < kernel.cols; ++j)
      k.at<float>((i - kr + m) % m, (j - kc + n) % n) = kernel.at<float>(i, j);
  cv::Mat fi, fk;
  cv::dft(padded, fi, cv::DFT_COMPLEX_OUTPUT);
  cv::dft(k, fk, cv::DFT_COMPLEX_OUTPUT);
  // W = conj(H) / (|H|^2 + nsr)
  cv::Mat planes[2];
  cv::split(fk, planes);
  cv::Mat mag2 = planes[0].mul(planes[0]) + planes[1].mul(planes[1]) + nsr;
  cv::Mat w_re, w_im;
  cv::divide(planes[0], mag2, w_re);
  cv::divide(-planes[1], mag2, w_im);
  cv::Mat w;
  cv::merge(std::vector<cv::Mat>{w_re, w_im}, w);
  cv::Mat prod, out;
  cv::mulSpectrums(fi, w, prod, 0);
  cv::idft(prod, out, cv::DFT_REAL_OUTPUT | cv::DFT_SCALE);
  return out(cv::Rect(0, 0, img.cols, img.rows)).clone();
}

}  // namespace

cv::Mat line_kernel(double angle_rad, double length_px) {
  const int half = static_cast<int>(std::ceil(length_px / 2.0)) + 1;
  const int size = 2 * half + 1;
  cv::Mat k = cv::Mat::zeros(size, size, CV_32F);
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const int steps = std::max(2, static_cast<int>(std::ceil(length_px * 4)));
  for (int i = 0; i <= steps; ++i) {
    const double t = -length_px / 2 + length_px * i / steps;
    const double x = half + t * c, y = half + t * s;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    // Bilinear splat keeps sub-pixel lengths and angles.
    k.at<float>(y0, x0) += static_cast<float>((1 - fx) * (1 - fy));
    k.at<float>(y0, x0 + 1) += static_cast<float>(fx * (1 - fy));
    k.at<float>(y0 + 1, x0) += static_cast<float>((1 - fx) * fy);
    k.at<float>(y0 + 1, x0 + 1) += static_cast<float>(fx * fy);
  }
  k /= cv::sum(k)[0];
  return k;
}

cv::Mat disc_kernel(double radius_px) {
  const int half = static_cast<int>(std::ceil(radius_px)) + 1;
  cv::Mat k = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32F);
  constexpr int kSub = 4;  // 4 x 4 samples per pixel: the rim is anti-aliased
  for (int y = -half; y <= half; ++y)
    for (int x = -half; x <= half; ++x) {
      int in = 0;
      for (int a = 0; a < kSub; ++a)
        for (int b = 0; b < kSub; ++b) {
          const double dx = x - 0.5 + (a + 0.5) / kSub, dy = y - 0.5 + (b + 0.5) / kSub;
          in += dx * dx + dy * dy <= radius_px * radius_px ? 1 : 0;
        }
      k.at<float>(y + half, x + half) = static_cast<float>(in);
    }
  k /= cv::sum(k)[0];
  return k;
}

cv::Mat MobifExtractor::compensated(const cv::Mat& gray, const PsfMap& psf, double& scale) const {
  cv::Mat img = params_.normalise_contrast ? normalise_contrast(gray, cv::Mat(), params_.target_stddev)
                                           : cv::Mat();
  if (img.empty()) gray.convertTo(img, CV_32F);
  const LinearPsf dom = psf.dominant();
  scale = (params_.always_half_res || dom.length_px >= params_.half_res_blur_px) ? 0.5 : 1.0;
  if (dom.length_px >= params_.quarter_res_blur_px) scale = 0.25;
  if (scale < 1.0) cv::resize(img, img, cv::Size(), scale, scale, cv::INTER_AREA);
  if (params_.compensation == BlurCompensation::kNone) return img;
  // Most frames are sharp: nothing to compensate, so no weight maps (0 + img * 1 would be img).
  const bool any = std::any_of(psf.clusters.begin(), psf.clusters.end(), [&](const LinearPsf& c) {
    return c.length_px >= params_.min_compensated_blur_px;
  });
  if (!any) return img;

  // Weight of each cluster per pixel: its tile indicator, bilinearly upsampled so tile seams are soft.
  cv::Mat out = cv::Mat::zeros(img.size(), CV_32F);
  cv::Mat residual = cv::Mat::ones(img.size(), CV_32F);
  for (std::size_t k = 0; k < psf.clusters.size(); ++k) {
    const LinearPsf& c = psf.clusters[k];
    if (c.length_px < params_.min_compensated_blur_px) continue;
    cv::Mat ind = cv::Mat::zeros(psf.rows, psf.cols, CV_32F);
    for (int i = 0; i < psf.rows * psf.cols; ++i)
      if (psf.patches[static_cast<std::size_t>(i)].cluster == static_cast<int>(k)) ind.at<float>(i / psf.cols, i % psf.cols) = 1;
    if (cv::countNonZero(ind) == 0) continue;
    cv::Mat wmap;
    cv::resize(ind, wmap, img.size(), 0, 0, cv::INTER_LINEAR);
    const double len = c.length_px * scale;
    cv::Mat filtered;
    if (c.shape == PsfShape::kDisc) {
      // A defocus is isotropic already: isotropising leaves it as it is.
      if (params_.compensation == BlurCompensation::kIsotropise) continue;
      filtered = wiener_deconvolve(img, disc_kernel(0.5 * len), params_.wiener_nsr);
    } else if (params_.compensation == BlurCompensation::kIsotropise) {
      cv::filter2D(img, filtered, CV_32F, line_kernel(c.angle_rad + std::numbers::pi / 2, len), cv::Point(-1, -1), 0,
                   cv::BORDER_REFLECT);
    } else {
      filtered = wiener_deconvolve(img, line_kernel(c.angle_rad, len), params_.wiener_nsr);
    }
    out += filtered.mul(wmap);
    residual -= wmap;
  }
  out += img.mul(residual);
  return out;
}

int feature_budget(cv::Size size, int per_vga) {
  return std::max(1, static_cast<int>(std::lround(per_vga * (static_cast<double>(size.area()) / (640.0 * 480.0)))));
}

std::vector<std::size_t> spread_selection(const std::vector<cv::KeyPoint>& kps, cv::Size size, int budget, int grid) {
  std::vector<std::size_t> order(kps.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // Strongest first; ties by position, so the choice does not depend on OpenCV's order.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (kps[a].response != kps[b].response) return kps[a].response > kps[b].response;
    if (kps[a].pt.y != kps[b].pt.y) return kps[a].pt.y < kps[b].pt.y;
    return kps[a].pt.x < kps[b].pt.x;
  });
  if (static_cast<int>(order.size()) <= budget) return order;
  grid = std::max(1, grid);
  const int share = budget / (grid * grid);
  std::vector<int> used(static_cast<std::size_t>(grid * grid), 0);
  std::vector<bool> taken(kps.size(), false);
  std::vector<std::size_t> out;
  auto cell = [&](const cv::KeyPoint& k) {
    const int cx = std::clamp(static_cast<int>(k.pt.x * grid / std::max(1, size.width)), 0, grid - 1);
    const int cy = std::clamp(static_cast<int>(k.pt.y * grid / std::max(1, size.height)), 0, grid - 1);
    return static_cast<std::size_t>(cy * grid + cx);
  };
  if (grid > 1)
    for (std::size_t i : order)
      if (int& u = used[cell(kps[i])]; u < share) {
        ++u;
        taken[i] = true;
        out.push_back(i);
      }
  for (std::size_t i : order) {
    if (static_cast<int>(out.size()) >= budget) break;
    if (!taken[i]) out.push_back(i);
  }
  std::vector<std::size_t> rank(kps.size());
  for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = r;
  std::sort(out.begin(), out.end(), [&](std::size_t a, std::size_t b) { return rank[a] < rank[b]; });
  return out;
}

cv::Mat normalise_reference(const cv::Mat& gray, const cv::Mat& mask, double target_std) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(gray, mean, stddev, mask);
  double lo = 0, hi = 0;
  cv::minMaxLoc(gray, &lo, &hi, nullptr, nullptr, mask);
  cv::Mat out;
  // The gain that brings the spread to target_std, and the largest that keeps [lo, hi] inside 0..255
  // about the new mean 128 (a clipped object is described as another image: see MOBIF.md).
  // Only a dim view (no pixel of the object in the upper half of the range): a plain object in good
  // light has a small spread too, and stretching those changed the office's clouds (MOBIF.md).
  const double reach = std::max({mean[0] - lo, hi - mean[0], 1.0});
  const double g = std::min(target_std / std::max(stddev[0], 1.0), 127.5 / reach);
  if (hi >= 128 || g <= 1.0) {
    gray.convertTo(out, CV_32F);
    return out;
  }
  gray.convertTo(out, CV_32F, g, 127.5 - g * mean[0]);
  return out;
}

FeatureSet MobifExtractor::describe(const cv::Mat& img, const cv::Mat& mask, double scale, int budget, bool spread) const {
  cv::Mat img8;
  img.convertTo(img8, CV_8U);
  // The mask is checked to be the input's size; only a reduced resolution of the same image resizes it.
  cv::Mat m;
  if (!mask.empty()) {
    if (mask.size() != img8.size()) cv::resize(mask, m, img8.size(), 0, 0, cv::INTER_NEAREST);
    else m = mask;
  }
  FeatureSet fs;
  fs.method = Method::kMobif;
  cv::Mat desc;
  if (!spread || params_.spatial_grid <= 1) {
    cv::SIFT::create(budget, 3, params_.contrast_threshold)->detectAndCompute(img8, m, fs.keypoints, desc);
  } else {
    std::vector<cv::KeyPoint> kps;
    cv::Mat all;
    cv::SIFT::create(budget * std::max(1, params_.candidate_factor), 3, params_.contrast_threshold)
        ->detectAndCompute(img8, m, kps, all);
    const auto keep = spread_selection(kps, img8.size(), budget, params_.spatial_grid);
    desc = cv::Mat(static_cast<int>(keep.size()), all.cols, all.type());
    for (std::size_t r = 0; r < keep.size(); ++r) {
      fs.keypoints.push_back(kps[keep[r]]);
      all.row(static_cast<int>(keep[r])).copyTo(desc.row(static_cast<int>(r)));
    }
  }
  fs.descriptors = sift_descriptors_to_u8(desc);
  if (scale < 1.0) {
    for (auto& kp : fs.keypoints) {
      kp.pt *= 1.0 / scale;
      kp.size /= static_cast<float>(scale);
    }
  }
  return fs;
}

FeatureSet MobifExtractor::extract_checked(const cv::Mat& gray, const cv::Mat& mask, const BlurPrior* prior) const {
  const PsfMap psf = estimate_psf_map(gray, params_.psf, prior);
  double scale = 1.0;
  const cv::Mat img = compensated(gray, psf, scale);
  return describe(img, mask, scale, feature_budget(gray.size(), params_.max_features), true);
}

std::vector<FeatureSet> MobifExtractor::extract_reference_checked(const cv::Mat& gray, const cv::Mat& mask) const {
  // Reference views are sharp: no PSF. A dim view is stretched like a frame, but measured on the
  // object and never clipped: the frames' whole-image stretch, on a small object on flat grey (a tiny
  // spread), amplified it 3-5x and clipped it to 8 bits, descriptors of a saturated object that no
  // frame matched (bench/recognition/README.md).
  const cv::Mat base = params_.normalise_contrast ? normalise_reference(gray, mask, params_.target_stddev) : [&] {
    cv::Mat f;
    gray.convertTo(f, CV_32F);
    return f;
  }();
  // A fixed budget: a reference view is mostly background, its size says nothing of the object's detail.
  const int budget = params_.reference_max_features;
  std::vector<FeatureSet> out{describe(base, mask, 1.0, budget, false)};
  for (double level : params_.reference_blur_levels_px) {
    // What the compensation makes of a frame blurred by `level` px in any direction: an L x L box.
    const double scale = (params_.always_half_res || level >= params_.half_res_blur_px) ? 0.5 : 1.0;
    cv::Mat img;
    cv::resize(base, img, cv::Size(), scale, scale, cv::INTER_AREA);
    const double len = level * scale;
    cv::filter2D(img, img, CV_32F, line_kernel(0.0, len), cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    cv::filter2D(img, img, CV_32F, line_kernel(std::numbers::pi / 2, len), cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    out.push_back(describe(img, mask, scale, budget, false));
  }
  return out;
}

}  // namespace smartobj::core::vision
