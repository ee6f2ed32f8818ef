#include "sim/scoring/slam_crlb.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "core/slam/measurement_model.hpp"

namespace smartobj::sim::scoring {

namespace {

using core::common::Pose2D;
using core::common::Time;

constexpr double kUninformativeMoteVar = 100.0 * 100.0;
constexpr double kRegisterRoundingVar = 1.0 / 12.0;  // 1 dB steps of the CC2420 register

// The truth pose at any time, linear between records; the queries come in time order.
class TruthPath {
 public:
  explicit TruthPath(const std::vector<core::slam::TruthPose>& poses) : poses_(poses) {
    if (poses_.empty()) throw std::invalid_argument("slam_crlb_rms: the log has no truth poses");
  }
  Pose2D at(Time t) {
    while (next_ + 1 < poses_.size() && poses_[next_ + 1].time <= t) ++next_;
    const auto& a = poses_[next_];
    if (t <= a.time || next_ + 1 == poses_.size()) return a.pose;
    const auto& b = poses_[next_ + 1];
    const double f = (t - a.time).seconds() / (b.time - a.time).seconds();
    return {a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
            core::common::wrap_angle(a.pose.theta + f * core::common::wrap_angle(b.pose.theta - a.pose.theta))};
  }

 private:
  const std::vector<core::slam::TruthPose>& poses_;
  std::size_t next_ = 0;
};

// The increment (delta_d, delta_theta) of the midpoint motion model that takes `from` to `to`.
std::pair<double, double> true_increment(const Pose2D& from, const Pose2D& to) {
  const double dtheta = core::common::wrap_angle(to.theta - from.theta);
  const double dx = to.x - from.x, dy = to.y - from.y;
  double d = std::hypot(dx, dy);
  if (d > 0.0 && std::cos(std::atan2(dy, dx) - (from.theta + 0.5 * dtheta)) < 0.0) d = -d;  // reversing
  return {d, dtheta};
}

Eigen::Matrix2d wheel_covariance(const WheelRandomWalk& w, double d, double dtheta) {
  const double l = std::abs(d - 0.5 * w.wheel_base_m * dtheta), r = std::abs(d + 0.5 * w.wheel_base_m * dtheta);
  const double s2 = w.sigma_per_sqrt_m * w.sigma_per_sqrt_m, b = w.wheel_base_m;
  Eigen::Matrix2d q;
  q << s2 * (l + r) / 4.0, s2 * (r - l) / (2.0 * b),
       s2 * (r - l) / (2.0 * b), s2 * (l + r) / (b * b);
  return q;
}

// One scalar measurement with Jacobian row H (the listed entries, zero elsewhere) and noise variance r.
template <std::size_t N>
void scalar_update(Eigen::MatrixXd& p, Eigen::VectorXd& ph, const std::array<std::pair<int, double>, N>& h, double r) {
  ph.setZero();
  for (const auto& [i, v] : h) ph += v * p.col(i);
  double s = r;
  for (const auto& [i, v] : h) s += v * ph(i);
  p.noalias() -= ph * ph.transpose() / s;
  p = 0.5 * (p + p.transpose()).eval();
}

// The noise of the log's fixes against its truth (SlamBoundModel::FixNoise::kMeasured): rms of the camera
// ranges' relative error, of their bearings' and of the headings' errors; empty for a kind with too few fixes.
struct MeasuredFixNoise {
  std::optional<double> range_fraction;
  std::optional<double> bearing_rad;
  std::optional<double> heading_rad;
};

MeasuredFixNoise measure_fix_noise(const core::slam::ReplayLog& log) {
  TruthPath truth(log.truth_poses);
  double range2 = 0.0, bearing2 = 0.0, heading2 = 0.0;
  int fixes = 0, headings = 0;
  for (const auto& e : log.events) {
    if (const auto* fix = std::get_if<core::slam::CameraFix>(&e)) {
      const auto mote = log.truth_motes.find(fix->mote_id);
      if (mote == log.truth_motes.end()) continue;
      const Pose2D at = truth.at(fix->time);
      const double dx = mote->second.x - at.x, dy = mote->second.y - at.y, d = std::hypot(dx, dy);
      if (d < core::slam::kMinLinearisableDistanceM) continue;
      const double range_error = (fix->range_m - d) / d;
      const double bearing_error = core::common::wrap_angle(fix->bearing_rad - (std::atan2(dy, dx) - at.theta));
      range2 += range_error * range_error;
      bearing2 += bearing_error * bearing_error;
      ++fixes;
    } else if (const auto* h = std::get_if<core::slam::HeadingFix>(&e)) {
      const double error = core::common::wrap_angle(h->heading_rad - truth.at(h->time).theta);
      heading2 += error * error;
      ++headings;
    }
  }
  // A zero rms (noise-free synthetic fixes) is floored so the bound's updates stay finite.
  auto rms = [](double sum2, int n) { return std::max(std::sqrt(sum2 / n), 1e-6); };
  MeasuredFixNoise out;
  if (fixes >= kMinFixesMeasured) {
    out.range_fraction = rms(range2, fixes);
    out.bearing_rad = rms(bearing2, fixes);
  }
  if (headings >= kMinFixesMeasured) out.heading_rad = rms(heading2, headings);
  return out;
}

}  // namespace

std::map<std::uint16_t, double> slam_crlb_rms(const core::slam::ReplayLog& log, const SlamBoundModel& model) {
  // State: robot (x, y, theta), then each mote's (x, y), then each mote's shadowing s.
  std::map<std::uint16_t, int> slot;
  for (const auto& [id, xy] : log.truth_motes) slot.emplace(id, static_cast<int>(slot.size()));
  const int motes = static_cast<int>(slot.size());
  const int n = 3 + 3 * motes;
  auto mote_index = [](int j) { return 3 + 2 * j; };
  auto shadow_index = [&](int j) { return 3 + 2 * motes + j; };

  const double shadow_var = model.sigma_db * model.sigma_db;
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < motes; ++j) {
    p(mote_index(j), mote_index(j)) = p(mote_index(j) + 1, mote_index(j) + 1) = kUninformativeMoteVar;
    p(shadow_index(j), shadow_index(j)) = shadow_var;
  }
  const double k = 10.0 * model.n_p / std::numbers::ln10;  // |d h / d distance| * distance

  const MeasuredFixNoise measured =
      model.fix_noise == SlamBoundModel::FixNoise::kMeasured ? measure_fix_noise(log) : MeasuredFixNoise{};
  TruthPath truth(log.truth_poses);
  Pose2D pose = log.truth_poses.front().pose;
  std::vector<bool> heard(static_cast<std::size_t>(motes), false);
  std::vector<Eigen::Vector2d> last_heard_at(static_cast<std::size_t>(motes));
  Eigen::VectorXd ph(n);

  for (const auto& e : log.events) {
    if (const auto* inc = std::get_if<core::ports::OdometryIncrement>(&e)) {
      const Pose2D next = truth.at(inc->time);
      const auto [d, dtheta] = true_increment(pose, next);
      const core::slam::MotionJacobians j = core::slam::motion_jacobians(pose, d, dtheta);
      const Eigen::Matrix2d q = model.wheels ? wheel_covariance(*model.wheels, d, dtheta)
                                             : core::slam::odometry_noise(model.odometry, d, dtheta);
      p.topRows(3) = j.f_x * p.topRows(3);
      p.leftCols(3) = p.leftCols(3) * j.f_x.transpose();
      p.topLeftCorner(3, 3) += j.f_u * q * j.f_u.transpose();
      pose = next;
      continue;
    }
    if (const auto* fix = std::get_if<core::slam::CameraFix>(&e); fix && model.camera_fixes) {
      const auto it = slot.find(fix->mote_id);
      if (it == slot.end()) continue;
      const Pose2D at = truth.at(fix->time);
      const auto& mt = log.truth_motes.at(fix->mote_id);
      const Eigen::Vector2d delta(mt.x - at.x, mt.y - at.y);  // robot to object
      const double d = delta.norm();
      if (d < core::slam::kMinLinearisableDistanceM) continue;
      const int mi = mote_index(it->second);
      const Eigen::Vector2d u = delta / d, b = Eigen::Vector2d(-delta.y(), delta.x()) / (d * d);
      const double sigma_range = measured.range_fraction ? *measured.range_fraction * d : fix->sigma_range_m;
      const double sigma_bearing = measured.bearing_rad.value_or(fix->sigma_bearing_rad);
      // Range |m - r| and bearing atan2(m - r) - theta: independent noises, one update each.
      scalar_update<4>(p, ph, {{{0, -u.x()}, {1, -u.y()}, {mi, u.x()}, {mi + 1, u.y()}}}, sigma_range * sigma_range);
      scalar_update<5>(p, ph, {{{0, -b.x()}, {1, -b.y()}, {2, -1.0}, {mi, b.x()}, {mi + 1, b.y()}}},
                       sigma_bearing * sigma_bearing);
      continue;
    }
    if (const auto* h = std::get_if<core::slam::HeadingFix>(&e); h && model.heading_fixes) {
      // A compass reading of the heading: H = e_theta, with its stated noise.
      const double sigma = measured.heading_rad.value_or(h->sigma_rad);
      scalar_update<1>(p, ph, {{{2, 1.0}}}, sigma * sigma);
      continue;
    }
    const auto* obs = std::get_if<core::slam::RangeObservation>(&e);
    if (!obs) continue;  // a range record is not this model's measurement
    const auto it = slot.find(obs->mote_id);
    if (it == slot.end()) continue;
    const int jm = it->second;
    const auto ju = static_cast<std::size_t>(jm);
    const Pose2D at = truth.at(obs->time);
    const Eigen::Vector2d r(at.x, at.y);
    const auto& mt = log.truth_motes.at(obs->mote_id);
    const Eigen::Vector2d delta = r - Eigen::Vector2d(mt.x, mt.y);
    const double d2 = delta.squaredNorm();
    if (d2 < core::slam::kMinLinearisableDistanceM * core::slam::kMinLinearisableDistanceM) continue;

    // The shadowing moves on by the robot's displacement since this mote's last packet.
    const int si = shadow_index(jm);
    if (heard[ju]) {
      const double moved = (r - last_heard_at[ju]).norm();
      const double rho = model.decorrelation_m > 0.0 ? std::exp(-moved / model.decorrelation_m) : 0.0;
      p.row(si) *= rho;
      p.col(si) *= rho;
      p(si, si) += shadow_var * (1.0 - rho * rho);
    }
    heard[ju] = true;
    last_heard_at[ju] = r;

    // H: -k delta / d^2 on the robot's x, y, +k delta / d^2 on the mote's, 1 on the shadowing.
    const Eigen::Vector2d g = k * delta / d2;
    const int mi = mote_index(jm);
    scalar_update<5>(p, ph, {{{0, -g.x()}, {1, -g.y()}, {mi, g.x()}, {mi + 1, g.y()}, {si, 1.0}}}, kRegisterRoundingVar);
  }

  std::map<std::uint16_t, double> out;
  for (const auto& [id, j] : slot) {
    if (!heard[static_cast<std::size_t>(j)]) continue;
    const int mi = mote_index(j);
    out[id] = std::sqrt(std::max(0.0, p(mi, mi) + p(mi + 1, mi + 1)));
  }
  return out;
}

}  // namespace smartobj::sim::scoring
