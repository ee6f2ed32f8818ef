#include "core/vision/floor_compass.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/vision/features.hpp"
#include "core/vision/recogniser.hpp"

namespace smartobj::core::vision {

namespace {

// a modulo 180 degrees, in [-90, 90) degrees: the angle between two undirected lines.
double wrap_half(double a) { return a - std::numbers::pi * std::floor(a / std::numbers::pi + 0.5); }

struct FloorSegment {
  double direction;  // radians, robot frame
  double length_m;
};

// The first image row whose centre pixel sees the floor within `range_m` (rows below it are nearer).
int first_row_within(const ports::CameraIntrinsics& k, const FloorCamera& cam, double range_m) {
  int lo = 0, hi = k.height;  // invariant: rows >= hi are within range (or the answer is k.height)
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    const auto p = floor_point(cam, normalised_from_pixel(k, k.cx, mid));
    if (p && std::hypot(p->x - cam.x_m, p->y - cam.y_m) <= range_m) hi = mid;
    else lo = mid + 1;
  }
  return lo;
}

}  // namespace

double wrap_quarter_turn(double a) {
  constexpr double kQuarter = std::numbers::pi / 2;
  return a - kQuarter * std::floor(a / kQuarter + 0.5);
}

std::optional<cv::Point2d> floor_point(const FloorCamera& camera, const cv::Point2d& n) {
  if (!std::isfinite(n.x) || !std::isfinite(n.y)) return std::nullopt;
  const double cp = std::cos(camera.pitch_rad), sp = std::sin(camera.pitch_rad);
  const double forward = cp + n.y * sp, left = -n.x, up = sp - n.y * cp;
  if (!(up < -1e-6)) return std::nullopt;
  const double t = camera.height_m / -up;
  const double cy = std::cos(camera.yaw_rad), sy = std::sin(camera.yaw_rad);
  return cv::Point2d(camera.x_m + t * (cy * forward - sy * left), camera.y_m + t * (sy * forward + cy * left));
}

std::optional<CompassReading> read_floor_compass(const cv::Mat& image, const ports::CameraIntrinsics& k,
                                                 const FloorCamera& camera, const FloorCompassConfig& params) {
  if (image.empty() || !(k.fx > 0) || !(k.fy > 0) || k.height != image.rows || k.width != image.cols ||
      !(params.hough_theta_rad > 0.0))
    return std::nullopt;
  const int top = first_row_within(k, camera, params.max_range_m);
  if (top >= image.rows - 8) return std::nullopt;
  const cv::Mat gray = to_gray(image)(cv::Range(top, image.rows), cv::Range::all());
  const int f = std::max(1, params.downsample);
  cv::Mat small, smooth, edges;
  if (f > 1) cv::resize(gray, small, cv::Size(), 1.0 / f, 1.0 / f, cv::INTER_AREA);
  else small = gray;
  // The Hough lengths are in pixels of the image searched: scaled so a segment means the same on the floor.
  cv::GaussianBlur(small, smooth, cv::Size(5, 5), 1.2 / f);
  cv::Canny(smooth, edges, 30, 90);
  std::vector<cv::Vec4i> lines;
  cv::HoughLinesP(edges, lines, 1, params.hough_theta_rad, std::max(8, 30 / f), std::max(6.0, 25.0 / f), 3);

  // Centre of a searched pixel in the full image. INTER_AREA averages blocks of the actual scale, which is
  // not f when f does not divide the size (cv::resize rounds it); with f dividing it this is f * c + (f - 1) / 2.
  const double sx = static_cast<double>(gray.cols) / small.cols, sy = static_cast<double>(gray.rows) / small.rows;
  const auto full = [&](int c, int r) { return cv::Point2d((c + 0.5) * sx - 0.5, (r + 0.5) * sy - 0.5 + top); };
  std::vector<FloorSegment> segments;
  double total = 0;
  for (const auto& l : lines) {
    const cv::Point2d p = full(l[0], l[1]), q = full(l[2], l[3]);
    const auto a = floor_point(camera, normalised_from_pixel(k, p.x, p.y));
    const auto b = floor_point(camera, normalised_from_pixel(k, q.x, q.y));
    if (!a || !b) continue;
    const cv::Point2d mid = 0.5 * (*a + *b), d = *b - *a;
    const double range = std::hypot(mid.x - camera.x_m, mid.y - camera.y_m);
    const double length = std::hypot(d.x, d.y);
    if (range < params.min_range_m || range > params.max_range_m || length < params.min_segment_m) continue;
    const double direction = std::atan2(d.y, d.x);
    const double radial = std::atan2(mid.y - camera.y_m, mid.x - camera.x_m);
    if (std::abs(wrap_half(direction - radial)) < params.radial_exclusion_rad) continue;
    segments.push_back({direction, length});
    total += length;
  }
  if (static_cast<int>(segments.size()) < params.min_segments) return std::nullopt;

  double c = 0, s = 0;
  for (const auto& g : segments) {
    c += g.length_m * std::cos(4 * g.direction);
    s += g.length_m * std::sin(4 * g.direction);
  }
  const double first = std::atan2(s, c) / 4;
  // Refined over the inliers: the weighted mean residual, and its spread for the reading's sigma.
  double w = 0, sum = 0, sum2 = 0;
  int n = 0;
  for (const auto& g : segments) {
    const double r = wrap_quarter_turn(g.direction - first);
    if (std::abs(r) > params.inlier_rad) continue;
    w += g.length_m;
    sum += g.length_m * r;
    sum2 += g.length_m * r * r;
    ++n;
  }
  if (n < params.min_segments || w < params.min_support_m || w < 0.5 * total) return std::nullopt;
  const double mean = sum / w;
  const double spread = std::sqrt(std::max(0.0, sum2 / w - mean * mean));
  CompassReading out;
  out.grid_in_robot_rad = wrap_quarter_turn(first + mean);
  out.sigma_rad = std::max(params.min_sigma_rad, spread / std::sqrt(static_cast<double>(n)));
  out.segments = n;
  out.support_m = w;
  return out;
}

}  // namespace smartobj::core::vision
