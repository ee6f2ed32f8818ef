#include "core/io/trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace smartobj::core::io {

namespace {

using core::common::Pose2D;

// a^-1 b: b in a's frame.
Pose2D between(const Pose2D& a, const Pose2D& b) { return a.inverse().compose(b); }

}  // namespace

ErrorStatistics error_statistics(std::vector<double> errors) {
  ErrorStatistics s;
  s.count = errors.size();
  if (errors.empty()) return s;
  double sum = 0.0, squares = 0.0;
  for (double e : errors) {
    sum += e;
    squares += e * e;
    s.max = std::max(s.max, e);
  }
  s.mean = sum / static_cast<double>(errors.size());
  s.rmse = std::sqrt(squares / static_cast<double>(errors.size()));
  std::sort(errors.begin(), errors.end());
  const std::size_t mid = errors.size() / 2;
  s.median = errors.size() % 2 ? errors[mid] : (errors[mid - 1] + errors[mid]) / 2;
  return s;
}

std::optional<TrajectoryErrors> trajectory_errors(const Trajectory& estimate, const Trajectory& truth,
                                                  double rpe_delta_m) {
  if (!(rpe_delta_m > 0.0)) throw std::invalid_argument("trajectory_errors: rpe_delta_m must be > 0");
  // Associate: each estimate with the true pose at its time.
  std::vector<Pose2D> est, ref;
  for (const StampedPose& e : estimate) {
    if (const auto t = pose_at(truth, e.time)) {
      est.push_back(e.pose);
      ref.push_back(*t);
    }
  }
  if (est.empty()) return std::nullopt;

  TrajectoryErrors out;
  out.rpe_delta_m = rpe_delta_m;
  std::vector<double> ate_xy, ate_theta;
  for (std::size_t i = 0; i < est.size(); ++i) {
    ate_xy.push_back(std::hypot(est[i].x - ref[i].x, est[i].y - ref[i].y));
    ate_theta.push_back(std::abs(core::common::wrap_angle(est[i].theta - ref[i].theta)));
  }
  out.ate_translation_m = error_statistics(std::move(ate_xy));
  out.ate_heading_rad = error_statistics(std::move(ate_theta));

  // Pairs by the true path's length, each starting where the previous ended (evo's all_pairs off).
  std::vector<double> rpe_xy, rpe_theta;
  std::size_t i = 0;
  double travelled = 0.0;
  for (std::size_t j = 1; j < ref.size(); ++j) {
    travelled += std::hypot(ref[j].x - ref[j - 1].x, ref[j].y - ref[j - 1].y);
    if (travelled < rpe_delta_m) continue;
    const Pose2D error = between(between(ref[i], ref[j]), between(est[i], est[j]));
    rpe_xy.push_back(std::hypot(error.x, error.y));
    rpe_theta.push_back(std::abs(error.theta));
    i = j;
    travelled = 0.0;
  }
  out.rpe_translation_m = error_statistics(std::move(rpe_xy));
  out.rpe_heading_rad = error_statistics(std::move(rpe_theta));
  return out;
}

}  // namespace smartobj::core::io
