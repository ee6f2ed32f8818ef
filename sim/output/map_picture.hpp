#pragma once
// The run's map picture: floor plan, furniture, objects, paths, robot poses, mote estimates with 3-sigma
// ellipses and live particle clouds, with axes in metres, a scale bar and a legend of every kind drawn.
// The world rectangle shown holds the plan's bounds, the paths, poses, mote estimates and labels, so none of
// them is cut at an edge; particles (a prior may spread far) and ellipses are clipped to it. Drawn with OpenCV
// primitives only, so equal inputs give equal PNG bytes.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/io/trajectory.hpp"
#include "sim/output/map_layout.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::output {

struct PathLayer {
  std::string label;
  core::io::Trajectory path;
  cv::Scalar color;  // BGR
};

// The robot's pose (true or estimated) at the picture's moment, drawn as an arrow along its heading.
struct PoseMark {
  std::string label;
  core::common::Pose2D pose;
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
  std::vector<PoseMark> poses;
  std::vector<MoteEstimateMark> motes;
  std::vector<std::vector<core::common::Point2D>> particle_clouds;
  std::vector<ObjectLabelMark> labels;
  std::string title;
  // The world rectangle shown; unset: map_view(). A video's frames share one so they share one size.
  std::optional<scenario::Bounds> view;
};

// The plan's bounds grown to hold every path, pose, mote estimate and label of `content`.
scenario::Bounds map_view(const MapContent& content);

// What draw_map put where, for tests and for callers that place things over the picture.
struct MapPictureInfo {
  std::vector<std::string> legend;  // the entries' texts, in order
  ScaleBar scale_bar;
  cv::Rect scale_bar_px;            // the bar itself
  std::vector<cv::Rect> text_boxes; // every text drawn on the plot, its axes and the title
  cv::Rect plot;                    // the world rectangle and its margin
};

cv::Mat draw_map(const MapContent& content, double pixels_per_m = 80.0, MapPictureInfo* info = nullptr);
void write_map_png(const MapContent& content, const std::string& path);

}  // namespace smartobj::sim::output
