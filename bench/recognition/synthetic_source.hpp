#pragma once
// Synthetic frames: each smart object is a planar poster (0.50 x 0.375 m) with its own procedural
// pattern and palette; dummies are posters with other patterns, including look-alikes that share a
// smart object's palette. Frames place the posters with a pinhole camera (640 x 480, f = 525 px) at
// 1-3 m (dummies 1.5-5 m) and +-45 deg, over a cluttered background. Motion blur is integrated over sub-exposures of
// a camera rotation (direction random, a little roll, so blur varies over the image); one frame in
// three is dim (gain 0.3 plus sensor noise).
#include <cstdint>

#include "bench/recognition/frame_source.hpp"

namespace smartobj::bench::recognition {

struct SyntheticConfig {
  std::uint64_t seed = 1;
  int objects = 8;
  int dummies = 12;                  // of which one look-alike per smart object where possible
  std::vector<double> view_yaw_deg = {-60, -30, 0, 30, 60};
  std::vector<double> view_distance_m = {1, 3, 5};
  double positive_fraction = 0.75;   // frames showing a smart object
};

class SyntheticFrameSource final : public FrameSource {
 public:
  explicit SyntheticFrameSource(SyntheticConfig params);
  const std::vector<ObjectModel>& objects() const override { return objects_; }
  TestFrame frame(int index, double blur_px) const override;
  static core::ports::CameraIntrinsics intrinsics();

 private:
  SyntheticConfig params_;
  std::vector<cv::Mat> object_textures_;
  std::vector<cv::Mat> dummy_textures_;
  std::vector<ObjectModel> objects_;
};

}  // namespace smartobj::bench::recognition
