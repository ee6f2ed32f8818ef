#include "bench/recognition/office_views_source.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "core/common/rng.hpp"
#include "core/vision/cloud_block.hpp"
#include "sim/camera/reference_views.hpp"
#include "sim/camera/simulated_camera.hpp"
#include "sim/cosim/descriptor_store.hpp"
#include "sim/cosim/scene_setup.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace smartobj::bench::recognition {
namespace {

using core::common::Point2D;
using core::common::Pose2D;
using core::common::Rng;
using core::common::Time;
namespace cam = sim::camera;
constexpr double kPi = std::numbers::pi;

double seg_distance(const Point2D& p, const Point2D& a, const Point2D& b) {
  const double vx = b.x - a.x, vy = b.y - a.y;
  const double l2 = vx * vx + vy * vy;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * vx + (p.y - a.y) * vy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * vx, p.y - a.y - t * vy);
}

bool segments_cross(const Point2D& a, const Point2D& b, const Point2D& c, const Point2D& d) {
  const auto orient = [](const Point2D& p, const Point2D& q, const Point2D& r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

// An axis-aligned (in its own frame) rectangle footprint with a top height.
struct Footprint {
  Pose2D pose;
  double half_x = 0, half_y = 0, top = 0;
};

Point2D to_local(const Footprint& f, const Point2D& p) {
  const double c = std::cos(f.pose.theta), s = std::sin(f.pose.theta);
  const double dx = p.x - f.pose.x, dy = p.y - f.pose.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

double rect_distance(const Footprint& f, const Point2D& p) {
  const Point2D l = to_local(f, p);
  return std::hypot(std::max(std::abs(l.x) - f.half_x, 0.0), std::max(std::abs(l.y) - f.half_y, 0.0));
}

// Liang-Barsky: the parameter range [t0, t1] of segment a->b inside the footprint, or false.
bool clip(const Footprint& f, const Point2D& a, const Point2D& b, double& t0, double& t1) {
  const Point2D la = to_local(f, a), lb = to_local(f, b);
  const double dx = lb.x - la.x, dy = lb.y - la.y;
  t0 = 0;
  t1 = 1;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {la.x + f.half_x, f.half_x - la.x, la.y + f.half_y, f.half_y - la.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

Footprint footprint_of(const sim::scenario::SceneObject& o) {
  const double sy = o.shape == sim::scenario::Shape::kCylinder ? o.size_x_m : o.size_y_m;
  return {o.pose, 0.5 * o.size_x_m, 0.5 * sy, o.base_z_m + o.height_m};
}

Footprint footprint_of(const sim::scenario::Furniture& f) { return {f.pose, 0.5 * f.size_x_m, 0.5 * f.size_y_m, f.height_m}; }

// Pinhole projection of world point (x, y, z) seen from camera pose c; false when behind the camera.
bool project(const cam::CameraPose3D& c, const core::ports::CameraIntrinsics& k, double x, double y, double z,
             cv::Point2f& out) {
  const double fx = std::cos(c.yaw) * std::cos(c.pitch), fy = std::sin(c.yaw) * std::cos(c.pitch), fz = std::sin(c.pitch);
  const double rx = std::sin(c.yaw), ry = -std::cos(c.yaw);  // right of the optical axis
  const double dx = -ry * fz, dy = rx * fz, dz = ry * fx - rx * fy;  // down = forward x right
  const double px = x - c.x, py = y - c.y, pz = z - c.z;
  const double depth = px * fx + py * fy + pz * fz;
  if (depth <= 0.05) return false;
  out = {static_cast<float>(k.cx + k.fx * (px * rx + py * ry) / depth),
         static_cast<float>(k.cy + k.fy * (px * dx + py * dy + pz * dz) / depth)};
  return true;
}

}  // namespace

OfficeViewsSource::OfficeViewsSource(OfficeViewConfig params) : params_(std::move(params)) {
  scenario_ = sim::scenario::load_scenario(params_.scenario);
  if (!scenario_.mission) throw std::runtime_error(params_.scenario + ": no mission section (descriptor settings)");
  settings_ = scenario_.mission->descriptors;
  if (!params_.distances_m.empty()) settings_.distances_m = params_.distances_m;
  if (params_.step_deg > 0) settings_.step_rad = params_.step_deg * kPi / 180.0;
  if (params_.budget_bytes > 0) settings_.budget_bytes = params_.budget_bytes;
  scene_ = std::make_unique<cam::Scene>(sim::cosim::scene_from_scenario(scenario_));
  const cam::Scene& scene = *scene_;
  const cam::CameraConfig config = sim::cosim::camera_config(scenario_);
  const auto cache = params_.cache_dir ? params_.cache_dir : sim::cosim::default_cache_dir();
  for (std::size_t i = 0; i < scenario_.objects.size(); ++i) {
    const auto& o = scenario_.objects[i];
    const bool lookalike = o.name.find("lookalike") != std::string::npos;
    if (!o.is_smart() && !lookalike) continue;
    OfficeTarget t;
    t.name = o.name;
    t.smart = o.is_smart();
    if (t.smart) {
      const cam::Solid* solid = nullptr;
      for (const auto& s : scene.objects)
        if (s.name == o.name) solid = &s;
      if (!solid) throw std::logic_error("no scene solid for " + o.name);
      // Exactly what the mote stores and the mission decodes.
      const auto stored = sim::cosim::descriptor_blocks(*solid, config, settings_, cache);
      std::vector<core::vision::Block> blocks;
      for (const auto& b : stored.blocks) blocks.push_back({b.sid, b.bytes});
      t.cloud = static_cast<int>(clouds_.size());
      clouds_.push_back(core::vision::cloud_from_blocks(blocks).cloud);
      cloud_names_.push_back(o.name);
      cloud_object_.push_back(static_cast<int>(i));
    }
    targets_.push_back(t);
    target_object_.push_back(static_cast<int>(i));
  }
  camera_ = std::make_unique<cam::SimulatedCamera>(scene, config, Rng::stream(params_.seed, "office-views-noise").next_u64());
}

OfficeViewsSource::~OfficeViewsSource() = default;

std::vector<cv::Mat> OfficeViewsSource::reference_images(int target) const {
  const auto& name = targets_[static_cast<std::size_t>(target)].name;
  std::vector<cv::Mat> out;
  for (const auto& s : scene_->objects)
    if (s.name == name) {
      cam::ReferenceViewConfig o;
      o.supersample = params_.ref_supersample;
      cam::ReferenceViewRenderer r(s, camera_->config(), o);
      for (const auto& v : r.render_ring(settings_.distances_m, settings_.step_rad * 180.0 / kPi)) out.push_back(v.image);
    }
  return out;
}

bool OfficeViewsSource::free_at(const Point2D& p) const {
  const double r = params_.robot_radius_m;
  const auto& b = scenario_.bounds;
  if (p.x < b.min.x + r || p.x > b.max.x - r || p.y < b.min.y + r || p.y > b.max.y - r) return false;
  for (const auto& w : scenario_.walls) {
    const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t k = 0; k < n; ++k)
      if (seg_distance(p, w.points[k], w.points[(k + 1) % w.points.size()]) < r + 0.5 * w.thickness_m) return false;
  }
  for (const auto& f : scenario_.furniture)
    if (rect_distance(footprint_of(f), p) < r) return false;
  for (const auto& o : scenario_.objects)
    if (o.base_z_m <= 0 && rect_distance(footprint_of(o), p) < r) return false;
  return true;
}

bool OfficeViewsSource::line_of_sight(const Point2D& from, int target) const {
  const auto& obj = scenario_.objects[static_cast<std::size_t>(target_object_[static_cast<std::size_t>(target)])];
  const Point2D to{obj.pose.x, obj.pose.y};
  for (const auto& w : scenario_.walls) {
    const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t k = 0; k < n; ++k)
      if (segments_cross(from, to, w.points[k], w.points[(k + 1) % w.points.size()])) return false;
  }
  // The sight line falls from the camera to the target's centre; anything whose top is above it where
  // the line leaves its footprint hides (part of) the target.
  const double zc = camera_->config().mount.height, zt = obj.base_z_m + 0.5 * obj.height_m;
  const auto hides = [&](const Footprint& f) {
    double t0 = 0, t1 = 0;
    if (!clip(f, from, to, t0, t1)) return false;
    if (t0 >= 0.999) return false;  // touches only at the target itself
    const double line = zc + std::min(t1, 0.98) * (zt - zc);
    return f.top > line;
  };
  for (const auto& f : scenario_.furniture) {
    const Footprint fp = footprint_of(f);
    if (rect_distance(fp, to) <= 0 && obj.base_z_m > 0) continue;  // the desk it stands on
    if (hides(fp)) return false;
  }
  for (const auto& o : scenario_.objects) {
    if (o.name == obj.name) continue;
    if (hides(footprint_of(o))) return false;
  }
  return true;
}

OfficeView OfficeViewsSource::view(int target, int k, bool turning) {
  const auto& obj = scenario_.objects[static_cast<std::size_t>(target_object_[static_cast<std::size_t>(target)])];
  const auto& tname = targets_[static_cast<std::size_t>(target)].name;
  Rng rng = Rng::stream(params_.seed, "office-view-" + tname + "-" + std::to_string(k));
  const auto& mount = camera_->config().mount;
  const Point2D o{obj.pose.x, obj.pose.y};
  OfficeView v;
  v.target = target;
  Pose2D robot;
  const core::ports::CameraIntrinsics& K = camera_->intrinsics();
  for (int attempt = 0; attempt < 2000 && !v.valid; ++attempt) {
    const double d = rng.uniform(params_.min_distance_m, params_.max_distance_m);
    const double phi = rng.uniform(-kPi, kPi);
    const double offset = rng.uniform(-params_.max_yaw_offset_rad, params_.max_yaw_offset_rad);
    const Point2D p{o.x + d * std::cos(phi), o.y + d * std::sin(phi)};
    if (!free_at(p)) continue;
    // Heading such that the camera (ahead of the robot centre on the mast) sees the target `offset`
    // off its optical axis; two fixed-point steps converge for a 0.15 m mount offset.
    robot = {p.x, p.y, std::atan2(o.y - p.y, o.x - p.x)};
    for (int it = 0; it < 3; ++it) {
      const Point2D c = robot.transform({mount.x, mount.y});
      robot.theta = core::common::wrap_angle(std::atan2(o.y - c.y, o.x - c.x) + offset - mount.yaw);
    }
    const Point2D c = robot.transform({mount.x, mount.y});
    if (!line_of_sight(c, target)) continue;
    v.distance_m = std::hypot(o.x - c.x, o.y - c.y);
    v.camera_pitch_rad = mount.pitch;
    v.yaw_offset_rad = offset;
    v.valid = true;
  }
  if (!v.valid) return v;
  const double omega = turning ? (rng.bernoulli(0.5) ? 1.0 : -1.0) * params_.turn_rate_rad_s : 0.0;
  const cam::Exposure ex = camera_->exposure();
  // A distinct time per view keeps the sensor noise independent between views.
  const Time mid = Time::from_seconds(100.0 + 10.0 * target + 0.25 * k);
  const auto history = cam::constant_twist_history(robot, mid, 0.0, omega);
  const Time end = mid + Time::from_seconds(0.5 * ex.duration.seconds());
  const cam::CapturedFrame cf = camera_->capture(history, end, ex);
  v.frame = cf.frame;
  if (v.frame.image.channels() == 4) cv::cvtColor(v.frame.image, v.frame.image, cv::COLOR_BGRA2BGR);
  v.omega_rad_s = omega;
  v.exposure_s = (v.frame.exposure_end - v.frame.exposure_start).seconds();
  const cam::CameraPose3D& pose = cf.camera_pose_mid;
  project(pose, K, o.x, o.y, obj.base_z_m + 0.5 * obj.height_m, v.centre);
  v.outline = outline_of(target_object_[static_cast<std::size_t>(target)], &pose);
  if (!v.outline.empty()) v.width_px = cv::boundingRect(v.outline).width;
  for (int o : cloud_object_) v.cloud_outlines.push_back(outline_of(o, &pose));
  return v;
}

std::vector<cv::Point2f> OfficeViewsSource::outline_of(int object, const void* camera_pose) const {
  const auto& pose = *static_cast<const cam::CameraPose3D*>(camera_pose);
  const auto& obj = scenario_.objects[static_cast<std::size_t>(object)];
  const Footprint f = footprint_of(obj);
  std::vector<cv::Point2f> corners, hull;
  const double ct = std::cos(f.pose.theta), st = std::sin(f.pose.theta);
  for (int i = 0; i < 8; ++i) {
    const double lx = (i & 1 ? 1 : -1) * f.half_x, ly = (i & 2 ? 1 : -1) * f.half_y;
    const double z = obj.base_z_m + (i & 4 ? obj.height_m : 0.0);
    cv::Point2f q;
    if (!project(pose, camera_->intrinsics(), obj.pose.x + ct * lx - st * ly, obj.pose.y + st * lx + ct * ly, z, q)) return {};
    corners.push_back(q);
  }
  cv::convexHull(corners, hull);
  return hull;
}

}  // namespace smartobj::bench::recognition
