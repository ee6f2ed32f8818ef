#pragma once
// MoBIF-style blur-robust features (design in core/vision/MOBIF.md): a PSF per cluster of patches,
// compensation of that PSF, photometric normalisation for dim frames, a DoG detector and 128-byte
// gradient-histogram descriptor (OpenCV's SIFT machinery) on the compensated image, and a cap that
// keeps only the strongest (most distinctive) responses.
#include <vector>

#include "core/vision/blur_psf.hpp"
#include "core/vision/features.hpp"

namespace smartobj::core::vision {

enum class BlurCompensation {
  kNone,        // PSF estimated but not used (ablation)
  kIsotropise,  // add the same box blur across the motion: the patch becomes isotropically blurred,
                // i.e. looks like the sharp patch seen from farther away, which a scale-invariant
                // detector/descriptor and a multi-distance cloud already cover
  kDeconvolve,  // Wiener deconvolution with the estimated box PSF
};

struct MobifConfig {
  PsfConfig psf;
  BlurCompensation compensation = BlurCompensation::kDeconvolve;
  // Shorter blur barely moves SIFT-like descriptors, and on smooth rendered frames the estimator
  // reports spurious 6-8 px blurs (floor texture under perspective): below this nothing is compensated.
  double min_compensated_blur_px = 10.0;
  double half_res_blur_px = 12.0;        // dominant blur above this: no detail left at full resolution
  // Detect from half resolution even without blur: same recognition rate on the synthetic posters at
  // 0 px and 3-4x faster than SIFT, but it halves the rate on the rendered frames (small objects), so
  // off: full resolution below half_res_blur_px.
  bool always_half_res = false;
  double quarter_res_blur_px = 1e9;      // dominant blur above this: quarter resolution (off by default)
  bool normalise_contrast = true;        // dim frames: stretch to a fixed grey-level spread
  double target_stddev = 50.0;           // grey levels after normalisation
  int max_features = 500;                // strongest DoG responses kept
  double contrast_threshold = 0.04;      // DoG threshold on the normalised image (SIFT default)
  double wiener_nsr = 0.02;              // noise-to-signal ratio of the Wiener filter
  // Reference views are also described after an isotropic L x L box blur for each L here (px), so the
  // cloud holds what an isotropised blurred frame looks like. Geometric steps of ~1.45.
  std::vector<double> reference_blur_levels_px = {9.0, 13.0, 19.0, 28.0};
};

class MobifExtractor final : public FeatureExtractor {
 public:
  explicit MobifExtractor(MobifConfig params = {}) : params_(params) {}
  Method method() const override { return Method::kMobif; }
  // The grey image the detector runs on (after normalisation and PSF compensation), and its scale
  // relative to the input (1 or 0.5). Exposed for tests and for inspecting the design.
  cv::Mat compensated(const cv::Mat& gray, const PsfMap& psf, double& scale) const;
  const MobifConfig& params() const { return params_; }

 private:
  FeatureSet extract_checked(const cv::Mat& gray, const cv::Mat& mask, const BlurPrior* prior) const override;
  std::vector<FeatureSet> extract_reference_checked(const cv::Mat& gray, const cv::Mat& mask) const override;
  // DoG detection + 128-byte description of a CV_32F image at `scale` of the input; keypoints are
  // returned in input coordinates.
  FeatureSet describe(const cv::Mat& img, const cv::Mat& mask, double scale) const;
  MobifConfig params_;
};

// Box PSF of `length_px` along `angle_rad`, CV_32F, sums to 1, odd square size (anti-aliased ends).
cv::Mat line_kernel(double angle_rad, double length_px);
// Uniform disc PSF (defocus) of `radius_px`, CV_32F, sums to 1, anti-aliased rim.
cv::Mat disc_kernel(double radius_px);

}  // namespace smartobj::core::vision
