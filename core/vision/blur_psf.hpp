#pragma once
// Estimation of a frame's blur point spread function (PSF): a motion blur's length and axis, or a
// defocus disc's radius, from the cepstrum of the frame's mean power spectrum (blur_cepstrum.hpp), with
// a confidence, fused with the odometry prior as an axis (see MOBIF.md for the reasons).
#include <vector>

#include <opencv2/core.hpp>

#include "core/ports/camera.hpp"
#include "core/vision/blur_cepstrum.hpp"
#include "core/vision/features.hpp"

namespace smartobj::core::vision {

enum class PsfShape {
  kLinear,  // box along angle_rad: motion blur
  kDisc,    // uniform disc: defocus (isotropic; angle_rad unused)
};

// A blur PSF. `length_px` is its extent in full-resolution pixels: the box's length, or the disc's
// diameter (twice the defocus radius), so thresholds on "how much blur" read the same for both.
struct LinearPsf {
  double angle_rad = 0.0;  // axis in [0, pi): theta and theta + pi are the same blur
  double length_px = 0.0;
  // 0 = no information (flat image, or no reading above the score threshold); towards 1 the cepstral
  // peak stands far above its noise. Weighs the estimate against the odometry prior.
  double confidence = 0.0;
  PsfShape shape = PsfShape::kLinear;
  double radius_px() const { return 0.5 * length_px; }
};

struct PsfConfig {
  int tile_px = 64;              // patch side of the map (full resolution)
  int max_length_px = 48;        // longest blur searched (full-resolution px)
  // Two analysis scales: full resolution reads 4-16 px, half resolution 6-48 px (a 64 px window holds
  // at least two zero lines of the longest blur at each).
  int fine_max_length_px = 16;
  double min_texture = 4.0;      // mean squared gradient (grey levels^2) for a window to count
  double min_line_score = 8.0;   // cepstral line depth (robust sigmas) that counts as a motion blur
  // Cepstral ring depth (sigmas of the profile's tail) for a defocus: a sharp poster on flat grey
  // reaches 13, a disc of radius 5 px 8-21 depending on the texture.
  double min_ring_score = 16.0;
  // A motion blur along d removes gradient energy along d: the image's gradient energy along d over that
  // across d must be below this, or the cepstral line is the texture's (staggered bricks) and not a blur.
  double max_anisotropy = 0.85;
  double prior_weight = 0.5;     // weight of the odometry prior against an estimate of confidence 1
  // Axes further apart than this (or lengths in a ratio above 2) are not averaged: one of the two is
  // wrong, and their mean would be wrong for both. The heavier one is kept.
  double max_fusion_gap_rad = 0.5;
};

struct PsfPatch {
  cv::Rect roi;        // full-resolution pixels
  LinearPsf estimate;  // the PSF of its cluster (fused with the prior where one was given)
  int cluster = -1;    // index into PsfMap::clusters
};

struct PsfMap {
  int tile_px = 64;
  int cols = 0, rows = 0;
  std::vector<PsfPatch> patches;   // row-major, cols x rows
  std::vector<LinearPsf> clusters; // one PSF per cluster
  // The PSF of the cluster that owns pixel (x, y).
  const LinearPsf& at(int x, int y) const;
  // The image's dominant blur: the cluster owning most patches, or a zero PSF if none.
  LinearPsf dominant() const;
};

// Fuses two estimates of one blur as axes (angles doubled), weighted by their confidence; see
// PsfConfig::max_fusion_gap_rad for estimates that disagree. The result's confidence is the larger one.
LinearPsf fuse_axial(const LinearPsf& a, const LinearPsf& b, double max_gap_rad);

// Odometry's prediction of the blur of a frame: first-order image motion of a pinhole camera over the
// exposure for a yaw rate (rotation about the camera's vertical axis, rad/s) and a forward speed (m/s)
// at an assumed scene depth (radial flow from the principal point). Per-pixel field (CV_32FC2).
BlurPrior blur_prior_from_motion(const ports::CameraIntrinsics& k, double exposure_s, double yaw_rate_rad_s,
                                 double forward_speed_m_s = 0.0, double depth_m = 2.0);

// The frame's PSF map. Below the score thresholds the estimate is zero (sharp) with confidence 0, and
// a prior, if given, is used alone.
PsfMap estimate_psf_map(const cv::Mat& gray, const PsfConfig& params = {}, const BlurPrior* prior = nullptr);

}  // namespace smartobj::core::vision
