#pragma once
// Per-patch estimation of a linear motion-blur point spread function (PSF) and clustering of the
// patches into regions of one PSF each: the published idea of MoBIF (see MOBIF.md for the reasons).
#include <vector>

#include <opencv2/core.hpp>

#include "core/ports/camera.hpp"
#include "core/vision/features.hpp"

namespace smartobj::core::vision {

// A box PSF of `length_px` (full-resolution pixels) along `angle_rad` (in [0, pi): a PSF is symmetric).
struct LinearPsf {
  double angle_rad = 0.0;
  double length_px = 0.0;
  double confidence = 0.0;  // 0 = no information (flat patch); up to ~1 for a clean box-blur signature
};

struct PsfConfig {
  int tile_px = 64;              // patch side at full resolution
  int analysis_downscale = 2;    // estimation runs at 1/2 resolution: 4x cheaper, blur < 6 px is harmless
  int max_length_px = 48;        // longest blur searched (full-resolution px)
  double min_texture = 4.0;      // mean squared gradient (grey levels^2, analysis resolution) for a usable patch
  double min_dip = 0.12;         // normalised autocorrelation dip that counts as a box-blur signature
  int directions = 12;           // directions searched over [0, pi): 15 deg steps
  int max_clusters = 3;          // distinct PSFs per image (e.g. background vs a nearby object under rotation)
  double residual_fraction = 0.15;  // patches unexplained by the clusters so far needed to open a new one
  double cluster_tol_px = 3.0;   // leader clustering radius in the (L cos 2a, L sin 2a) plane, plus 20 % of L
  double prior_weight = 0.5;     // weight of the odometry prior against a patch estimate of confidence 1
};

struct PsfPatch {
  cv::Rect roi;        // full-resolution pixels
  LinearPsf estimate;  // from the patch alone (fused with the prior where one was given)
  int cluster = -1;    // index into PsfMap::clusters
};

struct PsfMap {
  int tile_px = 64;
  int cols = 0, rows = 0;
  std::vector<PsfPatch> patches;   // row-major, cols x rows
  std::vector<LinearPsf> clusters; // one PSF per cluster; confidence = summed patch confidence
  // The PSF of the cluster that owns pixel (x, y).
  const LinearPsf& at(int x, int y) const;
  // Largest cluster by summed confidence (the image's dominant blur), or a zero PSF if none.
  LinearPsf dominant() const;
};

// Directional autocorrelation signature of one patch: for each of `directions` directions, the
// normalised autocorrelation (lags 0..max_lag) of the second derivative along that direction. Empty if
// the patch is too flat. `region` is CV_32F, about 1.45 x the patch side (room for rotation).
std::vector<float> patch_signature(const cv::Mat& region, int directions, int max_lag, double min_texture);

// The PSF whose signature dip is deepest in a (mean) signature; zero length if no dip reaches min_dip.
// Lengths are in the signature's pixels.
LinearPsf psf_from_signature(const std::vector<float>& sig, int directions, int max_lag, double min_dip);

// Odometry's prediction of the blur of a frame: first-order image motion of a pinhole camera over the
// exposure for a yaw rate (rotation about the camera's vertical axis, rad/s) and a forward speed (m/s)
// at an assumed scene depth (radial flow from the principal point). Per-pixel field (CV_32FC2).
BlurPrior blur_prior_from_motion(const ports::CameraIntrinsics& k, double exposure_s, double yaw_rate_rad_s,
                                 double forward_speed_m_s = 0.0, double depth_m = 2.0);

PsfMap estimate_psf_map(const cv::Mat& gray, const PsfConfig& params = {}, const BlurPrior* prior = nullptr);

}  // namespace smartobj::core::vision
