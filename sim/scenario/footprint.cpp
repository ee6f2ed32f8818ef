#include "sim/scenario/footprint.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace smartobj::sim::scenario {

namespace {

// Signed distance from a point to a box centred at the origin with half sizes (hx, hy): negative inside.
double signed_distance_to_box(const Point2D& p, double hx, double hy) {
  const double qx = std::abs(p.x) - hx, qy = std::abs(p.y) - hy;
  const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
  return outside + std::min(std::max(qx, qy), 0.0);
}

std::array<Point2D, 4> corners(const Footprint& f) {
  std::array<Point2D, 4> out;
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) out[i] = f.centre.transform({sx[i] * f.half_x_m, sy[i] * f.half_y_m});
  return out;
}

// Separating axes (Gottschalk's OBB test): the overlap of the two boxes' projections on each box's two axes;
// the smallest is how deep they interpenetrate, a negative one a gap along that axis.
double box_box(const Footprint& a, const Footprint& b) {
  const auto ca = corners(a), cb = corners(b);
  double depth = 1e300;
  for (const double theta : {a.centre.theta, a.centre.theta + M_PI / 2, b.centre.theta, b.centre.theta + M_PI / 2}) {
    const double ux = std::cos(theta), uy = std::sin(theta);
    double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
    for (const Point2D& p : ca) amin = std::min(amin, p.x * ux + p.y * uy), amax = std::max(amax, p.x * ux + p.y * uy);
    for (const Point2D& p : cb) bmin = std::min(bmin, p.x * ux + p.y * uy), bmax = std::max(bmax, p.x * ux + p.y * uy);
    depth = std::min(depth, std::min(amax, bmax) - std::max(amin, bmin));
  }
  return depth;
}

}  // namespace

double overlap_depth(const Footprint& a, const Footprint& b) {
  if (a.is_circle() && b.is_circle())
    return a.radius_m + b.radius_m - std::hypot(a.centre.x - b.centre.x, a.centre.y - b.centre.y);
  if (a.is_circle() || b.is_circle()) {
    const Footprint& c = a.is_circle() ? a : b;
    const Footprint& box = a.is_circle() ? b : a;
    const Point2D local = box.centre.inverse().transform({c.centre.x, c.centre.y});
    return c.radius_m - signed_distance_to_box(local, box.half_x_m, box.half_y_m);
  }
  return box_box(a, b);
}

std::vector<Footprint> wall_footprints(const Wall& w) {
  std::vector<Footprint> out;
  const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
  for (std::size_t k = 0; k < n; ++k) {
    const Point2D& a = w.points[k];
    const Point2D& b = w.points[(k + 1) % w.points.size()];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    out.push_back(Footprint::box({(a.x + b.x) / 2, (a.y + b.y) / 2, std::atan2(b.y - a.y, b.x - a.x)},
                                 length + w.thickness_m, w.thickness_m));
  }
  return out;
}

Footprint footprint_of(const Furniture& f) { return Footprint::box(f.pose, f.size_x_m, f.size_y_m); }

Footprint footprint_of(const SceneObject& o) {
  if (o.shape == Shape::kCylinder) return Footprint::circle({o.pose.x, o.pose.y}, o.size_x_m / 2);
  return Footprint::box(o.pose, o.size_x_m, o.size_y_m);
}

Footprint robot_footprint(const Robot& r) { return Footprint::box(r.start, r.body_length_m, r.body_width_m); }

std::vector<Footprint> boundary_footprints(const Bounds& b) {
  // Thick enough that nothing reaches through; only their inner faces, on the bounds, matter.
  constexpr double t = 1.0;
  const double w = b.max.x - b.min.x + 2 * t, h = b.max.y - b.min.y + 2 * t;
  const double cx = (b.min.x + b.max.x) / 2, cy = (b.min.y + b.max.y) / 2;
  return {Footprint::box({cx, b.min.y - t / 2, 0.0}, w, t), Footprint::box({b.max.x + t / 2, cy, 0.0}, t, h),
          Footprint::box({cx, b.max.y + t / 2, 0.0}, w, t), Footprint::box({b.min.x - t / 2, cy, 0.0}, t, h)};
}

}  // namespace smartobj::sim::scenario
