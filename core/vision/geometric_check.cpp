#include "core/vision/geometric_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace smartobj::core::vision {
namespace {

struct Hypothesis {
  double log_s = 0, angle = 0;
  cv::Point2d centre;
  double half_diag = 0;  // predicted object half-diagonal in the frame
};

double angle_diff_deg(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180) d -= 360;
  if (d < -180) d += 360;
  return d;
}

Hypothesis predict(const cv::KeyPoint& q, const CloudEntry& e) {
  Hypothesis h;
  const double s = q.size / std::max(e.size, 1e-3f);
  h.log_s = std::log(s);
  h.angle = angle_diff_deg(q.angle, e.angle_deg);
  // OpenCV keypoint angles and this rotation share one sense in (x right, y down) image coordinates
  // (checked by the recogniser test with a rotated, pasted poster).
  const double r = h.angle * std::numbers::pi / 180.0;
  const double c = std::cos(r), sn = std::sin(r);
  const double dx = s * (c * e.ref_dx - sn * e.ref_dy), dy = s * (sn * e.ref_dx + c * e.ref_dy);
  h.centre = {q.pt.x - dx, q.pt.y - dy};
  h.half_diag = s * std::hypot(e.half_width, e.half_height);
  return h;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

GeometryResult summarise(const FeatureSet& frame, const DescriptorCloud& cloud,
                         const std::vector<Correspondence>& matches, const std::vector<int>& idx) {
  GeometryResult g;
  std::vector<double> xs, ys, ls, as, ws, hs, ds;
  for (int i : idx) {
    const auto& m = matches[static_cast<std::size_t>(i)];
    const auto& q = frame.keypoints[static_cast<std::size_t>(m.query)];
    const auto& e = cloud.entries[static_cast<std::size_t>(m.cloud)];
    const Hypothesis h = predict(q, e);
    xs.push_back(h.centre.x);
    ys.push_back(h.centre.y);
    ls.push_back(h.log_s);
    as.push_back(h.angle);
    ws.push_back(std::exp(h.log_s) * e.half_width);
    hs.push_back(std::exp(h.log_s) * e.half_height);
    ds.push_back(e.view_distance_m / std::exp(h.log_s));
  }
  g.inliers = idx;
  g.centre = cv::Point2f(static_cast<float>(median(xs)), static_cast<float>(median(ys)));
  g.scale = std::exp(median(ls));
  g.angle_deg = median(as);
  g.half_extent = cv::Size2f(static_cast<float>(median(ws)), static_cast<float>(median(hs)));
  g.distance_m = median(ds);
  return g;
}

}  // namespace

GeometryResult verify_geometry(const FeatureSet& frame, const DescriptorCloud& cloud,
                               const std::vector<Correspondence>& matches, const GeometryConfig& params) {
  std::vector<Hypothesis> hyp;
  hyp.reserve(matches.size());
  for (const auto& m : matches)
    hyp.push_back(predict(frame.keypoints[static_cast<std::size_t>(m.query)], cloud.entries[static_cast<std::size_t>(m.cloud)]));
  // One-point consensus: every correspondence is a hypothesis, scored by the distinct frame points and
  // distinct cloud entries that agree with it (a repeated point must not vote twice).
  std::vector<int> best;
  for (std::size_t i = 0; i < hyp.size(); ++i) {
    std::vector<int> agree;
    std::set<int> qs, cs;
    for (std::size_t j = 0; j < hyp.size(); ++j) {
      if (std::abs(hyp[j].log_s - hyp[i].log_s) > params.max_log_scale_diff) continue;
      if (std::abs(angle_diff_deg(hyp[j].angle, hyp[i].angle)) > params.max_angle_diff_deg) continue;
      if (cv::norm(hyp[j].centre - hyp[i].centre) > params.centre_tol * hyp[i].half_diag) continue;
      if (!qs.insert(matches[j].query).second || !cs.insert(matches[j].cloud).second) continue;
      agree.push_back(static_cast<int>(j));
    }
    if (agree.size() > best.size()) best = std::move(agree);
  }
  if (best.empty()) return {};
  GeometryResult g = summarise(frame, cloud, matches, best);
  g.ok = static_cast<int>(best.size()) >= params.min_inliers;
  return g;
}

GeometryResult pose_from_all(const FeatureSet& frame, const DescriptorCloud& cloud,
                             const std::vector<Correspondence>& matches) {
  std::vector<int> all(matches.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  if (all.empty()) return {};
  GeometryResult g = summarise(frame, cloud, matches, all);
  g.ok = true;
  return g;
}

}  // namespace smartobj::core::vision
