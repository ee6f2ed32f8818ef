#include "sim/camera/reference_views.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace smartobj::sim::camera {
namespace {

Scene single_object_scene(Solid object, const ReferenceViewConfig& o) {
  Scene s;
  s.has_floor = o.with_floor;
  s.floor = o.floor;
  s.lighting = o.lighting;
  s.background_bgr = o.background_bgr;
  object.pose = {};
  s.objects.push_back(std::move(object));
  return s;
}

// The reference views' camera: the robot's, as an ideal pinhole, with the rows added below.
core::ports::CameraIntrinsics reference_intrinsics(const CameraConfig& config, const ReferenceViewConfig& options) {
  auto k = camera::intrinsics(config);
  k.k1 = k.k2 = 0.0;  // reference views are ideal pinhole images
  k.height += std::max(0, options.extend_below_px);
  return k;
}

// The same camera at `s` times the resolution, pixel centres kept at integer coordinates.
core::ports::CameraIntrinsics supersampled(core::ports::CameraIntrinsics k, int s) {
  s = std::max(1, s);
  k.fx *= s;
  k.fy *= s;
  k.cx = (k.cx + 0.5) * s - 0.5;
  k.cy = (k.cy + 0.5) * s - 0.5;
  k.width *= s;
  k.height *= s;
  return k;
}

}  // namespace

ReferenceViewRenderer::ReferenceViewRenderer(const Solid& object, const CameraConfig& config,
                                             const ReferenceViewConfig& options)
    : object_(object),
      config_((validate(config), config)),
      options_(options),
      k_(reference_intrinsics(config, options)),
      renderer_(single_object_scene(object, options), supersampled(k_, options.supersample), config.near_m,
                config.far_m) {}

ReferenceView ReferenceViewRenderer::render(double distance_m, double bearing_rad) { return render_at(distance_m, bearing_rad, true); }

ReferenceView ReferenceViewRenderer::render_at(double distance_m, double bearing_rad, bool magnify) {
  if (!(distance_m > 0.5 * std::max(object_.size_x, object_.size_y) + config_.near_m))
    throw std::invalid_argument("reference view: distance must put the camera outside the object");
  ReferenceView v;
  v.distance_m = distance_m;
  v.bearing_rad = bearing_rad;
  v.camera.x = distance_m * std::cos(bearing_rad);
  v.camera.y = distance_m * std::sin(bearing_rad);
  v.camera.z = config_.mount.height;
  v.camera.yaw = core::common::wrap_angle(bearing_rad + std::numbers::pi);
  const double centre_z = object_.base_z + 0.5 * object_.size_z;
  v.camera.pitch = options_.aim_pitch ? std::atan2(centre_z - v.camera.z, distance_m) : config_.mount.pitch;
  // Forward axis (cos yaw cos pitch, sin yaw cos pitch, sin pitch) dotted with camera -> centre.
  v.depth_m = std::cos(v.camera.pitch) * distance_m + std::sin(v.camera.pitch) * (centre_z - v.camera.z);
  const double across = object_.shape == Shape::kCylinder ? object_.size_x : std::max(object_.size_x, object_.size_y);
  const double extent_px = k_.fx * std::max(across, object_.size_z) / v.depth_m;
  v.zoom = magnify && options_.min_object_px > 0 ? std::clamp(options_.min_object_px / extent_px, 1.0, std::max(1.0, options_.max_zoom)) : 1.0;
  core::ports::CameraIntrinsics k = k_;
  if (v.zoom > 1.0) {
    // The centre's ray below the optical axis (camera down = forward x right), kept where the unzoomed
    // camera puts it relative to the object: the principal point moves so the centre lands mid-image.
    const double down = std::sin(v.camera.pitch) * distance_m - std::cos(v.camera.pitch) * (centre_z - v.camera.z);
    k.fx *= v.zoom;
    k.fy *= v.zoom;
    k.cx = 0.5 * (k.width - 1);
    k.cy = 0.5 * (k.height - 1) - k.fy * down / v.depth_m;
  }
  renderer_.set_intrinsics(supersampled(k, options_.supersample));
  cv::cvtColor(renderer_.render(v.camera), v.image, cv::COLOR_BGRA2BGR);
  if (v.image.cols != k_.width) cv::resize(v.image, v.image, cv::Size(k_.width, k_.height), 0, 0, cv::INTER_AREA);
  return v;
}

std::vector<ReferenceView> ReferenceViewRenderer::render_ring(const std::vector<double>& distances_m, double step_deg) {
  if (!(step_deg > 0.0 && step_deg <= 360.0)) throw std::invalid_argument("reference view: step_deg must be in (0, 360]");
  std::vector<ReferenceView> views;
  const int steps = static_cast<int>(std::floor(360.0 / step_deg + 1e-9));
  for (double d : distances_m)
    for (int i = 0; i < steps; ++i) {
      ReferenceView v = render(d, core::common::deg_to_rad(step_deg * i));
      if (v.zoom > 1.0 && options_.with_plain_views) views.push_back(render_at(d, v.bearing_rad, false));
      views.push_back(std::move(v));
    }
  return views;
}

}  // namespace smartobj::sim::camera
