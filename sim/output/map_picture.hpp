#pragma once
// The run's map picture: floor plan, furniture, objects, paths, mote estimates with 3-sigma ellipses and
// live particle clouds. Drawn with OpenCV primitives only, so equal inputs give equal PNG bytes.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/io/trajectory.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::output {

struct PathLayer {
  std::string label;
  core::io::Trajectory path;
  cv::Scalar color;  // BGR
};

struct MoteEstimateMark {
  std::string label;
  core::common::Point2D mean;
  double cov_xx = 0, cov_xy = 0, cov_yy = 0;  // drawn as a 3-sigma ellipse
};

// A mote the robot labelled with the object its camera found (the mission's result).
struct ObjectLabelMark {
  std::string label;
  core::common::Point2D position;
  bool correct = true;  // drawn green when it sits on the mote's own object, red otherwise
};

struct MapContent {
  const scenario::Scenario* scenario = nullptr;
  std::vector<PathLayer> paths;
  std::vector<MoteEstimateMark> motes;
  std::vector<std::vector<core::common::Point2D>> particle_clouds;
  std::vector<ObjectLabelMark> labels;
  std::string title;
};

cv::Mat draw_map(const MapContent& content, double pixels_per_m = 80.0);
void write_map_png(const MapContent& content, const std::string& path);

}  // namespace smartobj::sim::output
