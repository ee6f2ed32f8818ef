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
  // Feature budget of a frame: this many for 640 x 480, in proportion to the area for other sizes.
  // 1000: on the photographs 0.97 of sharp objects against 0.86 at 500 (SIFT, unbounded: 1.00).
  int max_features = 1000;
  // Features kept per reference view, whatever its size (it is mostly background); the cloud keeps
  // CloudConfig::max_features_per_view of them.
  int reference_max_features = 500;
  // Frames: the budget is shared over a spatial_grid x spatial_grid grid first (each cell keeps its
  // strongest responses up to an equal share), the rest goes to the strongest left anywhere, so a
  // cluttered corner cannot take the whole budget from the object. 1 = plain strongest-first.
  // Reference views (the object alone on a plain background) keep the strongest first.
  int spatial_grid = 4;
  int candidate_factor = 2;              // DoG responses described per budgeted feature before the grid choice
  double contrast_threshold = 0.04;      // DoG threshold on the normalised image (SIFT default)
  double wiener_nsr = 0.005;             // noise-to-signal ratio of the Wiener filter (MOBIF.md)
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
  // `budget`: features kept; `spread`: choose them by the spatial grid (frames) or strongest first.
  FeatureSet describe(const cv::Mat& img, const cv::Mat& mask, double scale, int budget, bool spread) const;
  MobifConfig params_;
};

// Box PSF of `length_px` along `angle_rad`, CV_32F, sums to 1, odd square size (anti-aliased ends).
cv::Mat line_kernel(double angle_rad, double length_px);
// The feature budget of an image of `size` for `per_vga` features at 640 x 480 (at least 1).
int feature_budget(cv::Size size, int per_vga);
// Indices of at most `budget` keypoints: each of the grid x grid cells of `size` first keeps its
// strongest up to budget / grid^2, then the strongest of the rest anywhere; sorted strongest first.
std::vector<std::size_t> spread_selection(const std::vector<cv::KeyPoint>& kps, cv::Size size, int budget, int grid);
// A reference view's grey image, normalised like a frame (normalise_contrast) but measured on the
// object (mask) and never clipped: when no pixel of the object reaches 128 (a dim view), the gain that
// brings its grey-level spread to `target_std`, capped so that its darkest and brightest pixels stay
// within 0..255; otherwise the view as it is.
cv::Mat normalise_reference(const cv::Mat& gray, const cv::Mat& mask, double target_std);
// Uniform disc PSF (defocus) of `radius_px`, CV_32F, sums to 1, anti-aliased rim.
cv::Mat disc_kernel(double radius_px);

}  // namespace smartobj::core::vision
