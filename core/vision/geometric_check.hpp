#pragma once
// Geometric verification of ratio-test correspondences. Each correspondence alone predicts a
// similarity (scale ratio, rotation, object centre) because both keypoints carry scale and orientation
// and the cloud entry knows its offset from the object centre. A true object gives many agreeing
// predictions; a dummy that shares a few descriptors (same logo, same colour blobs) gives scattered ones.
#include <vector>

#include <opencv2/core.hpp>

#include "core/vision/descriptor_cloud.hpp"
#include "core/vision/matcher.hpp"

namespace smartobj::core::vision {

struct GeometryConfig {
  double max_log_scale_diff = 0.45;  // |ln s_i - ln s_j|: ~x1.57; out-of-plane views distort scale
  double max_angle_diff_deg = 30.0;  // SIFT orientation noise plus in-plane view change
  double centre_tol = 0.35;          // centre disagreement allowed, as a fraction of the object half-diagonal
  int min_inliers = 5;               // agreeing correspondences needed to declare the object present
};

struct GeometryResult {
  bool ok = false;
  std::vector<int> inliers;  // indices into the correspondence list
  double scale = 0;          // frame px per reference px
  double angle_deg = 0;      // frame minus reference orientation
  cv::Point2f centre;        // object centre in the frame
  cv::Size2f half_extent;    // object half width/height in the frame
  double distance_m = 0;     // median over inliers of view_distance * ref_size / frame_size
};

GeometryResult verify_geometry(const FeatureSet& frame, const DescriptorCloud& cloud,
                               const std::vector<Correspondence>& matches, const GeometryConfig& params = {});

// Object position and extent from a set of correspondences without geometric verification (used
// when the check is switched off): medians of the per-correspondence predictions.
GeometryResult pose_from_all(const FeatureSet& frame, const DescriptorCloud& cloud,
                             const std::vector<Correspondence>& matches);

}  // namespace smartobj::core::vision
