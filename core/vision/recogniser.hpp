#pragma once
// Frame + descriptor cloud -> is the object there, where, how far. Works on any subset of the cloud
// (blocks lost on the radio simply are not in it): only a handful of correspondences is needed.
#include <opencv2/core.hpp>

#include "core/ports/camera.hpp"
#include "core/vision/geometric_check.hpp"
#include "core/vision/matcher.hpp"

namespace smartobj::core::vision {

struct RecogniserConfig {
  MatchConfig match;                // ratio 0.49, brute force
  GeometryConfig geometry;          // min 5 agreeing correspondences
  bool geometric_check = true;      // off: the paper's plain count of correspondences
  int min_correspondences = 8;      // presence threshold without the geometric check
  int early_stop = 30;              // correspondences gathered before trying to conclude
};

struct Recognition {
  bool present = false;
  cv::Point2f centre;          // object centre in the image (px)
  cv::Rect2f box;              // predicted object extent (px)
  double bearing_rad = 0;      // from the optical axis, positive to the LEFT (counter-clockwise seen
                               // from above, as robot yaw); NaN without intrinsics
  // Depth of the object's centre along the optical axis: the reference view's depth x reference size /
  // frame size (image scale measures depth, not range: an object 35 degrees off-axis at the same range
  // looks 1.2x nearer). object_sighting.hpp turns it and `centre` into a floor position.
  double distance_m = 0;
  double confidence = 0;       // inliers / (inliers + min_inliers), in [0, 1)
  int correspondences = 0;     // ratio-test matches examined
  int inliers = 0;             // geometrically consistent among them
  std::vector<cv::Point2f> inlier_points;  // their frame keypoints (px), for drawing (paper Fig. 3)
};

// Image point (u, v) as normalised pinhole coordinates (x right, y down, at depth 1) with the radial
// distortion (k1, k2) removed; NaN without intrinsics.
cv::Point2d normalised_from_pixel(const ports::CameraIntrinsics& k, double u, double v);
// Bearing of image point (u, v) from the optical axis, positive to the left, distortion removed.
double bearing_from_pixel(const ports::CameraIntrinsics& k, double u, double v);

class Recogniser {
 public:
  // Keeps a pointer to `cloud`: it must outlive the recogniser.
  Recogniser(const DescriptorCloud& cloud, RecogniserConfig params = {});
  // `matches`, when given, gets the ratio-test correspondences examined (Recognition::correspondences of them).
  Recognition recognise(const FeatureSet& frame, const ports::CameraIntrinsics& intrinsics,
                        std::vector<Correspondence>* matches = nullptr) const;
  Recognition recognise(const ports::CameraFrame& frame, const FeatureExtractor& extractor,
                        const BlurPrior* prior = nullptr) const;
  const RecogniserConfig& params() const { return params_; }

 private:
  RecogniserConfig params_;
  CloudMatcher matcher_;
};

}  // namespace smartobj::core::vision
