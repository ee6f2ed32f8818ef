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

struct MobifParams {
  PsfParams psf;
  BlurCompensation compensation = BlurCompensation::kDeconvolve;
  double min_compensated_blur_px = 6.0;  // shorter blur barely moves SIFT-like descriptors
  double half_res_blur_px = 12.0;        // dominant blur above this: no detail left at full resolution
  // Detect from half resolution even without blur: same recognition rate on the benchmark at 0 px,
  // 3-4x faster than full-resolution SIFT (OpenCV's SIFT doubles its input first, so the finest
  // octave still sees the original pixel pitch); false = full resolution below half_res_blur_px.
  bool always_half_res = true;
  double quarter_res_blur_px = 1e9;      // dominant blur above this: quarter resolution (off by default)
  bool normalise_contrast = true;        // dim frames: stretch to a fixed grey-level spread
  double target_stddev = 50.0;           // grey levels after normalisation
  int max_features = 1000;               // strongest DoG responses kept
  double contrast_threshold = 0.03;      // DoG threshold on the normalised image (SIFT's default 0.04)
  double wiener_nsr = 0.02;              // noise-to-signal ratio of the Wiener filter
  // Reference views are also described after an isotropic L x L box blur for each L here (px), so the
  // cloud holds what an isotropised blurred frame looks like. Geometric steps of ~1.45.
  std::vector<double> reference_blur_levels_px = {9.0, 13.0, 19.0, 28.0};
};

class MobifExtractor final : public FeatureExtractor {
 public:
  explicit MobifExtractor(MobifParams params = {}) : params_(params) {}
  Method method() const override { return Method::kMobif; }
  FeatureSet extract(const cv::Mat& image, const cv::Mat& mask, const BlurPrior* prior) const override;
  std::vector<FeatureSet> extract_reference(const cv::Mat& image, const cv::Mat& mask) const override;
  // The grey image the detector runs on (after normalisation and PSF compensation), and its scale
  // relative to the input (1 or 0.5). Exposed for tests and for inspecting the design.
  cv::Mat compensated(const cv::Mat& gray, const PsfMap& psf, double& scale) const;
  const MobifParams& params() const { return params_; }

 private:
  // DoG detection + 128-byte description of a CV_32F image at `scale` of the input; keypoints are
  // returned in input coordinates.
  FeatureSet describe(const cv::Mat& img, const cv::Mat& mask, double scale) const;
  MobifParams params_;
};

// Box PSF of `length_px` along `angle_rad`, CV_32F, sums to 1, odd square size (anti-aliased ends).
cv::Mat line_kernel(double angle_rad, double length_px);

}  // namespace smartobj::core::vision
