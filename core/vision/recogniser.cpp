#include "core/vision/recogniser.hpp"

#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>

namespace smartobj::core::vision {

cv::Point2d normalised_from_pixel(const ports::CameraIntrinsics& k, double u, double v) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (k.fx <= 0 || k.fy <= 0) return {nan, nan};
  if (k.k1 == 0 && k.k2 == 0) return {(u - k.cx) / k.fx, (v - k.cy) / k.fy};
  cv::Mat cam = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::Mat dist = (cv::Mat_<double>(1, 4) << k.k1, k.k2, 0, 0);
  std::vector<cv::Point2d> in{{u, v}}, out;
  cv::undistortPoints(in, out, cam, dist);
  return out[0];
}

double bearing_from_pixel(const ports::CameraIntrinsics& k, double u, double v) {
  return std::atan2(-normalised_from_pixel(k, u, v).x, 1.0);
}

Recogniser::Recogniser(const DescriptorCloud& cloud, RecogniserConfig params)
    : params_(params), matcher_(cloud, params.match.backend) {}

Recognition Recogniser::recognise(const FeatureSet& frame, const ports::CameraIntrinsics& intrinsics,
                                  std::vector<Correspondence>* matches_out) const {
  Recognition r;
  MatchConfig mp = params_.match;
  mp.early_stop = params_.early_stop;
  std::size_t visited = 0;
  std::vector<Correspondence> matches = matcher_.match(frame, mp, 0, visited);
  GeometryResult g;
  const auto conclude = [&]() {
    if (params_.geometric_check) {
      g = verify_geometry(frame, matcher_.cloud(), matches, params_.geometry);
    } else {
      g = pose_from_all(frame, matcher_.cloud(), matches);
      g.ok = static_cast<int>(matches.size()) >= params_.min_correspondences;
    }
    return g.ok;
  };
  // The paper's early stop: conclude as soon as enough correspondences agree; otherwise keep matching.
  while (!conclude() && visited < frame.size()) {
    std::vector<Correspondence> more = matcher_.match(frame, mp, visited, visited);
    matches.insert(matches.end(), more.begin(), more.end());
    mp.early_stop = static_cast<int>(matches.size()) + params_.early_stop;
  }
  r.correspondences = static_cast<int>(matches.size());
  r.inliers = static_cast<int>(g.inliers.size());
  r.present = g.ok;
  const int need = params_.geometric_check ? params_.geometry.min_inliers : params_.min_correspondences;
  r.confidence = static_cast<double>(r.inliers) / (r.inliers + need);
  if (!g.inliers.empty()) {
    r.centre = g.centre;
    r.box = cv::Rect2f(g.centre.x - g.half_extent.width, g.centre.y - g.half_extent.height, 2 * g.half_extent.width,
                       2 * g.half_extent.height);
    r.distance_m = g.distance_m;
    r.bearing_rad = bearing_from_pixel(intrinsics, g.centre.x, g.centre.y);
    r.inlier_points.reserve(g.inliers.size());
    for (int i : g.inliers) r.inlier_points.push_back(frame.keypoints[static_cast<std::size_t>(matches[static_cast<std::size_t>(i)].query)].pt);
  }
  if (matches_out) *matches_out = std::move(matches);
  return r;
}

Recognition Recogniser::recognise(const ports::CameraFrame& frame, const FeatureExtractor& extractor,
                                  const BlurPrior* prior) const {
  return recognise(extractor.extract(frame.pixels(), cv::Mat(), prior), frame.intrinsics);
}

}  // namespace smartobj::core::vision
