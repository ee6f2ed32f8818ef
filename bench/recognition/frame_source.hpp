#pragma once
// Where bench_recognition's frames come from. The synthetic source (textured planes under
// homographies, real motion blur by integrating rotated sub-exposures) is the default; a source
// backed by sim/camera's renderer can be plugged in behind the same interface.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/ports/camera.hpp"
#include "core/vision/descriptor_cloud.hpp"

namespace smartobj::bench::recognition {

struct ObjectModel {
  std::string name;
  std::vector<core::vision::ReferenceView> views;  // e.g. 30 deg steps x 1, 3, 5 m
};

struct TestFrame {
  core::ports::CameraFrame frame;
  int object = -1;                 // smart object in view (index into objects()), -1 = none
  std::vector<cv::Point2f> outline;  // its image outline (empty if none)
  double blur_px = 0;              // nominal blur length at the image centre
  core::vision::BlurPrior prior;   // odometry-predicted blur (per-pixel field), with odometry noise
  bool dim = false;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual const std::vector<ObjectModel>& objects() const = 0;
  // Frame `index` with `blur_px` of motion blur; the same index gives the same scene at every blur
  // level and for every method (common random numbers).
  virtual TestFrame frame(int index, double blur_px) const = 0;
};

}  // namespace smartobj::bench::recognition
