#pragma once
// Reference views of one object on a neutral background, from given distances and bearings: what the
// recognition module builds an object's descriptor cloud from (e.g. every 20-30 degrees at 1, 3, 5 m).
#include <vector>

#include <opencv2/core/mat.hpp>

#include "sim/camera/camera_config.hpp"
#include "sim/camera/camera_pose.hpp"
#include "sim/camera/scene.hpp"
#include "sim/camera/scene_renderer.hpp"

namespace smartobj::sim::camera {

struct ReferenceViewConfig {
  cv::Scalar background_bgr{128, 128, 128};
  bool with_floor = false;  // true: the object stands on `floor` instead of floating on the background
  Floor floor;
  // Soft light from above and the camera side; override for dim or harsh views.
  Lighting lighting{0.55, {{Light::Type::kDirectional, 0.3, 0.2, 1.0, 0.45, 0.0}}, 1.0};
  // false: the camera keeps the mount's pitch (what the robot would see); true: it tilts to the centre.
  bool aim_pitch = false;
  // Rendered at this many times the resolution and area-averaged down: 1 = one sample per pixel.
  int supersample = 1;
  // Rows added below the image (the optical axis stays where the camera config puts it): with the
  // mount's pitch an object on the floor 1 m away projects across the bottom edge of a 640 x 480 view,
  // so its reference view was cut in half. A taller sensor keeps every pixel where the robot's camera
  // would put it (same perspective, same off-axis stretch) and adds the part it would cut.
  int extend_below_px = 0;
  // A view in which the object's larger side would span fewer pixels than this is rendered magnified, as
  // a crop about the object of a finer sensor at the same place (same perspective, same off-axis rays),
  // at most `max_zoom` times. 0: off, as descriptor clouds are built: on small cylinders it did not raise
  // recognition and it cost the office's objects (bench/recognition/README.md); kept for diagnosis.
  double min_object_px = 0.0;
  double max_zoom = 4.0;
  // render_ring keeps each plain view beside its magnified one.
  bool with_plain_views = true;
};

struct ReferenceView {
  double distance_m = 0.0;   // camera to the object's axis, horizontally
  // Depth of the object's centre along the optical axis: what the image scale of the view measures, and
  // what the cloud stores with each descriptor (the recogniser's distance is this, scaled).
  double depth_m = 0.0;
  double bearing_rad = 0.0;  // direction from the object to the camera, in the object's frame
  // Magnification of the view (ReferenceViewConfig::min_object_px); the robot's camera sees the object
  // at this view's image scale from depth_m / zoom.
  double zoom = 1.0;
  CameraPose3D camera;
  cv::Mat image;             // BGR CV_8UC3, sharp and noise-free, at the camera config's resolution
};

class ReferenceViewRenderer {
 public:
  // The object is placed at the origin with yaw 0 (its pose is ignored). One GL context for all views.
  ReferenceViewRenderer(const Solid& object, const CameraConfig& config, const ReferenceViewConfig& options = {});

  // The camera stands at `distance_m` from the object's axis at `bearing_rad`, at the mount height,
  // facing the object.
  ReferenceView render(double distance_m, double bearing_rad);
  // Every step_deg degrees around, at each distance (a view magnified by min_object_px after its plain one).
  std::vector<ReferenceView> render_ring(const std::vector<double>& distances_m, double step_deg);

  const core::ports::CameraIntrinsics& intrinsics() const { return k_; }

 private:
  ReferenceView render_at(double distance_m, double bearing_rad, bool magnify);
  Solid object_;
  CameraConfig config_;
  ReferenceViewConfig options_;
  core::ports::CameraIntrinsics k_;
  SceneRenderer renderer_;
};

}  // namespace smartobj::sim::camera
