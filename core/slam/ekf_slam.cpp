#include "core/slam/ekf_slam.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace smartobj::core::slam {

namespace {

// A covariance this large no longer fits in cache, and the update is bound by memory traffic: computing the
// upper triangle and mirroring it (bit-identical, P being exactly symmetric) reads half the matrix, and the
// mirrored half is written with streaming stores that skip reading it. In cache, the plain loop is faster.
constexpr Eigen::Index kMirrorFrom = 1448;  // 16 MB of covariance
constexpr Eigen::Index kTile = 32;          // a tile and its mirror stay in L1 while the mirror is written

// Out of line: inlined, it changed the code of the small-map loop beside it (8 motes: 240 -> 300 ns).
template <class Block>
[[gnu::noinline]] void joseph_upper_mirrored(Block p, const Eigen::VectorXd& k, const Eigen::VectorXd& v, const Eigen::VectorXd& w) {
  const Eigen::Index n = p.rows();
  for (Eigen::Index c0 = 0; c0 < n; c0 += kTile) {
    const Eigen::Index c1 = std::min(c0 + kTile, n);
    for (Eigen::Index r0 = 0; r0 <= c0; r0 += kTile) {
      const Eigen::Index r1 = std::min(r0 + kTile, n);
      const bool diagonal = r0 == c0;
      for (Eigen::Index c = c0; c < c1; ++c) {
        const double kc = k(c), vc = v(c), wc = w(c);
        for (Eigen::Index r = r0, end = diagonal ? c + 1 : r1; r < end; ++r) p(r, c) += w(r) * wc - (k(r) * vc + v(r) * kc);
      }
      for (Eigen::Index r = r0; r < r1; ++r) {
        double* col = &p(0, r);
        Eigen::Index c = diagonal ? r + 1 : c0;
#if defined(__SSE2__)
        if (!diagonal) {
          if (reinterpret_cast<std::uintptr_t>(col + c) % 16 != 0) {
            col[c] = p(r, c);
            ++c;
          }
          for (; c + 1 < c1; c += 2) _mm_stream_pd(col + c, _mm_set_pd(p(r, c + 1), p(r, c)));
        }
#endif
        for (; c < c1; ++c) col[c] = p(r, c);
      }
    }
  }
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

}  // namespace

EkfSlam::EkfSlam(const common::Pose2D& initial_pose, const Eigen::Matrix3d& initial_cov, MotionNoise noise,
                 OdometryBiasPrior bias_prior, double shadowing_sigma_db, std::array<double, 2> calibration_sigma)
    : noise_(noise) {
  if (shadowing_sigma_db > 0.0) {
    block_ = 3;
    shadowing_prior_var_ = shadowing_sigma_db * shadowing_sigma_db;
  }
  if (bias_prior.curvature_sigma_rad_per_m > 0.0) curvature_index_ = robot_dim_++;
  if (bias_prior.turn_scale_sigma > 0.0) turn_scale_index_ = robot_dim_++;
  for (int c = 0; c < 2; ++c)
    if (calibration_sigma[c] > 0.0) calibration_index_[c] = robot_dim_++;
  dim_ = static_cast<std::size_t>(robot_dim_);
  reserve(dim_ + static_cast<std::size_t>(block_) * 8);
  mu_.head<3>() << initial_pose.x, initial_pose.y, common::wrap_angle(initial_pose.theta);
  P_.topLeftCorner<3, 3>() = 0.5 * (initial_cov + initial_cov.transpose());
  // The bias starts at zero (the nominal geometry), independent of the pose.
  if (curvature_index_ >= 0)
    P_(curvature_index_, curvature_index_) = bias_prior.curvature_sigma_rad_per_m * bias_prior.curvature_sigma_rad_per_m;
  if (turn_scale_index_ >= 0)
    P_(turn_scale_index_, turn_scale_index_) = bias_prior.turn_scale_sigma * bias_prior.turn_scale_sigma;
  for (int c = 0; c < 2; ++c)
    if (calibration_index_[c] >= 0) P_(calibration_index_[c], calibration_index_[c]) = calibration_sigma[c] * calibration_sigma[c];
}

void EkfSlam::reserve(std::size_t dim) {
  const auto cap = static_cast<std::size_t>(mu_.size());
  if (dim <= cap) return;
  std::size_t new_cap = cap == 0 ? dim : cap;
  while (new_cap < dim) new_cap *= 2;
  const auto nc = static_cast<Eigen::Index>(new_cap);
  const auto d = static_cast<Eigen::Index>(dim_);
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(nc);
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(nc, nc);
  if (cap > 0) {
    mu.head(d) = mu_.head(d);
    p.topLeftCorner(d, d) = P_.topLeftCorner(d, d);
  }
  mu_.swap(mu);
  P_.swap(p);
}

void EkfSlam::predict(const ports::OdometryIncrement& u) {
  using RobotMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 7, 7>;
  const BiasedMotion bm = biased_motion(pose(), u.delta_distance_m, u.delta_theta_rad, bias_mean());
  const Eigen::Matrix2d q = odometry_noise(noise_, u.delta_distance_m, u.delta_theta_rad);
  mu_.head<3>() << bm.after.x, bm.after.y, bm.after.theta;

  // F = [f_pose f_bias 0; 0 I] on the robot block; the bias and the calibration are constant.
  const Eigen::Index r = robot_dim_;
  RobotMatrix f = RobotMatrix::Identity(r, r);
  f.topLeftCorner<3, 3>() = bm.f_pose;
  if (curvature_index_ >= 0) f.block<3, 1>(0, curvature_index_) = bm.f_bias.col(0);
  if (turn_scale_index_ >= 0) f.block<3, 1>(0, turn_scale_index_) = bm.f_bias.col(1);
  RobotMatrix g_q_g = RobotMatrix::Zero(r, r);
  g_q_g.topLeftCorner<3, 3>() = bm.f_noise * q * bm.f_noise.transpose();
  const RobotMatrix prr = P_.topLeftCorner(r, r);
  const RobotMatrix prr_new = f * prr * f.transpose() + g_q_g;
  P_.topLeftCorner(r, r) = 0.5 * (prr_new + prr_new.transpose());
  const auto m = static_cast<Eigen::Index>(dim_) - r;
  if (m > 0) {
    // Only the pose rows of P_rm change: P_pose,m <- [f_pose f_bias] P_robot,m.
    P_.block(0, r, 3, m) = f.topRows(3) * P_.block(0, r, r, m);
    P_.block(r, 0, m, 3) = P_.block(0, r, 3, m).transpose();
  }
}

OdometryBias EkfSlam::bias_mean() const {
  OdometryBias b;
  if (curvature_index_ >= 0) b.curvature_rad_per_m = mu_(curvature_index_);
  if (turn_scale_index_ >= 0) b.turn_scale = mu_(turn_scale_index_);
  return b;
}

SensorCalibrationEstimate EkfSlam::calibration() const {
  SensorCalibrationEstimate e;
  if (const Eigen::Index i = calibration_index_[0]; i >= 0) e.first = mu_(i), e.first_sigma = std::sqrt(P_(i, i));
  if (const Eigen::Index i = calibration_index_[1]; i >= 0) e.second = mu_(i), e.second_sigma = std::sqrt(P_(i, i));
  return e;
}

OdometryBiasEstimate EkfSlam::odometry_bias() const {
  OdometryBiasEstimate e;
  e.mean = bias_mean();
  if (curvature_index_ >= 0) e.curvature_sigma_rad_per_m = std::sqrt(P_(curvature_index_, curvature_index_));
  if (turn_scale_index_ >= 0) e.turn_scale_sigma = std::sqrt(P_(turn_scale_index_, turn_scale_index_));
  return e;
}

bool EkfSlam::add_mote(std::uint16_t id, const Eigen::Vector2d& mean, const Eigen::Matrix2d& offset_cov,
                       const ShadowingJoin& shadowing, const Eigen::Matrix2d& calibration_jacobian) {
  if (index_.count(id) != 0) return false;
  reserve(dim_ + static_cast<std::size_t>(block_));
  const auto n = static_cast<Eigen::Index>(dim_);
  mu_.segment<2>(n) = mean;
  // m = p + delta: rows of m equal the rows of p (robot x, y) against everything already in the state.
  P_.block(n, 0, 2, n) = P_.block(0, 0, 2, n);
  P_.block(0, n, n, 2) = P_.block(0, 0, n, 2);
  const Eigen::Matrix2d sym = 0.5 * (offset_cov + offset_cov.transpose());
  P_.block<2, 2>(n, n) = P_.topLeftCorner<2, 2>() + sym;
  bool calibrated = false;
  for (int c = 0; c < 2; ++c) calibrated = calibrated || (calibration_index_[c] >= 0 && !calibration_jacobian.col(c).isZero());
  if (calibrated) {
    // Rows of m = rows of p + J rows of c: A P with A = E_p + J E_c; P_mm = A P A^T + offset_cov.
    Eigen::MatrixXd rows = P_.block(0, 0, 2, n);
    for (int c = 0; c < 2; ++c)
      if (calibration_index_[c] >= 0) rows += calibration_jacobian.col(c) * P_.block(calibration_index_[c], 0, 1, n);
    Eigen::Matrix2d mm = rows.leftCols<2>();
    for (int c = 0; c < 2; ++c)
      if (calibration_index_[c] >= 0) mm += rows.col(calibration_index_[c]) * calibration_jacobian.col(c).transpose();
    P_.block(n, 0, 2, n) = rows;
    P_.block(0, n, n, 2) = rows.transpose();
    P_.block<2, 2>(n, n) = 0.5 * (mm + mm.transpose()) + sym;
  }
  if (block_ == 3) {
    // The shadowing is independent of the robot; it is correlated with the offset only (the initialiser's
    // places and shadowing means were estimated together).
    const Eigen::Index s = n + 2;
    mu_(s) = shadowing.mean;
    P_.row(s).head(n + 3).setZero();
    P_.col(s).head(n + 3).setZero();
    P_(s, s) = shadowing.variance > 0.0 ? shadowing.variance : shadowing_prior_var_;
    P_(n, s) = P_(s, n) = shadowing.cross.x();
    P_(n + 1, s) = P_(s, n + 1) = shadowing.cross.y();
  }
  index_[id] = n;
  order_.push_back(id);
  dim_ += static_cast<std::size_t>(block_);
  return true;
}

void EkfSlam::predict_shadowing(std::uint16_t id, double rho) {
  if (block_ != 3) return;
  const Eigen::Index s = offset_of(id) + 2;
  const auto n = static_cast<Eigen::Index>(dim_);
  mu_(s) *= rho;
  P_.row(s).head(n) *= rho;
  P_.col(s).head(n) *= rho;  // the diagonal entry has now been scaled by rho^2
  P_(s, s) += (1.0 - rho * rho) * shadowing_prior_var_;
}

double EkfSlam::shadowing_mean(std::uint16_t id) const { return block_ == 3 ? mu_(offset_of(id) + 2) : 0.0; }

UpdateOutcome EkfSlam::update(std::uint16_t id, const ScalarMeasurement& meas, double gate_nis) {
  assert(meas.variance > 0.0);
  const Eigen::Index j = offset_of(id);
  const auto n = static_cast<Eigen::Index>(dim_);
  auto p = P_.topLeftCorner(n, n);
  const double hx = meas.d_robot(0), hy = meas.d_robot(1), hmx = meas.d_mote(0), hmy = meas.d_mote(1);
  const double ht = meas.d_theta;

  // v = P H^T from four (five) columns of P; H P H^T from the sub-block (read through v).
  Eigen::VectorXd v = p.col(0) * hx + p.col(1) * hy + p.col(j) * hmx + p.col(j + 1) * hmy;
  if (ht != 0.0) v += p.col(2) * ht;
  double hph = hx * v(0) + hy * v(1) + ht * v(2) + hmx * v(j) + hmy * v(j + 1);
  if (meas.d_shadowing != 0.0 && block_ == 3) {
    v += p.col(j + 2) * meas.d_shadowing;
    hph = hx * v(0) + hy * v(1) + ht * v(2) + hmx * v(j) + hmy * v(j + 1) + meas.d_shadowing * v(j + 2);
  }
  if (estimates_calibration()) {
    // v gains the calibration columns; H P H^T is then read through the whole of v's support.
    for (int c = 0; c < 2; ++c)
      if (calibration_index_[c] >= 0 && meas.d_calibration[c] != 0.0) v += p.col(calibration_index_[c]) * meas.d_calibration[c];
    hph = hx * v(0) + hy * v(1) + ht * v(2) + hmx * v(j) + hmy * v(j + 1);
    if (meas.d_shadowing != 0.0 && block_ == 3) hph += meas.d_shadowing * v(j + 2);
    for (int c = 0; c < 2; ++c)
      if (calibration_index_[c] >= 0) hph += meas.d_calibration[c] * v(calibration_index_[c]);
  }
  const double s = hph + meas.variance;
  return apply_scalar(v, s, meas.innovation, gate_nis);
}

double EkfSlam::predicted_variance(std::uint16_t id, const ScalarMeasurement& meas) const {
  const Eigen::Index j = offset_of(id);
  Eigen::Matrix<double, 8, 1> h = Eigen::Matrix<double, 8, 1>::Zero();
  Eigen::Matrix<Eigen::Index, 8, 1> at;
  at << 0, 1, 2, j, j + 1, block_ == 3 ? j + 2 : j, std::max<Eigen::Index>(calibration_index_[0], 0),
      std::max<Eigen::Index>(calibration_index_[1], 0);
  h << meas.d_robot(0), meas.d_robot(1), meas.d_theta, meas.d_mote(0), meas.d_mote(1),
      block_ == 3 ? meas.d_shadowing : 0.0, calibration_index_[0] >= 0 ? meas.d_calibration[0] : 0.0,
      calibration_index_[1] >= 0 ? meas.d_calibration[1] : 0.0;
  double hph = 0.0;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b) hph += h(a) * P_(at(a), at(b)) * h(b);
  return hph;
}

UpdateOutcome EkfSlam::update_heading(double innovation, double variance, double gate_nis) {
  assert(variance > 0.0);
  const auto n = static_cast<Eigen::Index>(dim_);
  const Eigen::VectorXd v = P_.topLeftCorner(n, n).col(2);  // P H^T with H = e_theta
  return apply_scalar(v, v(2) + variance, innovation, gate_nis);
}

UpdateOutcome EkfSlam::apply_scalar(const Eigen::VectorXd& v, double s, double innovation, double gate_nis) {
  const auto n = static_cast<Eigen::Index>(dim_);
  auto p = P_.topLeftCorner(n, n);
  UpdateOutcome out;
  out.nis = innovation * innovation / s;
  out.innovation_variance = s;
  if (!(s > 0.0) || (gate_nis > 0.0 && out.nis > gate_nis)) return out;

  const Eigen::VectorXd k = v / s;
  mu_.head(n) += k * innovation;
  mu_(2) = common::wrap_angle(mu_(2));
  // Joseph form, scalar case: P <- P + w w^T - (k v^T + v k^T), w = sqrt(s) k. Entry (r, c) and (c, r)
  // are the same products summed in swapped order, so the result is bit-exactly symmetric.
  const Eigen::VectorXd w = std::sqrt(s) * k;
  if (n >= kMirrorFrom) {
    joseph_upper_mirrored(p, k, v, w);
  } else {
    for (Eigen::Index c = 0; c < n; ++c) {
      const double kc = k(c), vc = v(c), wc = w(c);
      for (Eigen::Index r = 0; r < n; ++r) p(r, c) += w(r) * wc - (k(r) * vc + v(r) * kc);
    }
  }
  out.applied = true;
  return out;
}

bool EkfSlam::remove_mote(std::uint16_t id) {
  const auto it = index_.find(id);
  if (it == index_.end()) return false;
  const Eigen::Index j = it->second;
  const auto n = static_cast<Eigen::Index>(dim_);
  const Eigen::Index b = block_;
  const Eigen::Index tail = n - j - b;
  if (tail > 0) {
    // Overlapping blocks: evaluate the source first.
    mu_.segment(j, tail) = mu_.segment(j + b, tail).eval();
    P_.block(j, 0, tail, n) = P_.block(j + b, 0, tail, n).eval();
    P_.block(0, j, n, tail) = P_.block(0, j + b, n, tail).eval();
  }
  // The freed rows and columns are rewritten by the next add_mote; zero them so no stale value can leak.
  mu_.segment(n - b, b).setZero();
  P_.block(n - b, 0, b, n).setZero();
  P_.block(0, n - b, n, b).setZero();
  index_.erase(it);
  for (auto& [other, offset] : index_)
    if (offset > j) offset -= b;
  order_.erase(std::find(order_.begin(), order_.end(), id));
  dim_ -= static_cast<std::size_t>(b);
  return true;
}

Eigen::Index EkfSlam::offset_of(std::uint16_t id) const {
  const auto it = index_.find(id);
  assert(it != index_.end());
  return it->second;
}

Eigen::Vector2d EkfSlam::mote_mean(std::uint16_t id) const { return mu_.segment<2>(offset_of(id)); }

Eigen::Matrix2d EkfSlam::mote_cov(std::uint16_t id) const {
  const Eigen::Index j = offset_of(id);
  return P_.block<2, 2>(j, j);
}

Eigen::Matrix<double, 2, 3> EkfSlam::mote_pose_cross_cov(std::uint16_t id) const {
  return P_.block<2, 3>(offset_of(id), 0);
}

Eigen::Matrix2d EkfSlam::relative_cov(std::uint16_t id) const {
  const Eigen::Index j = offset_of(id);
  const Eigen::Matrix2d cross = P_.block<2, 2>(j, 0);
  return P_.block<2, 2>(j, j) + P_.topLeftCorner<2, 2>() - cross - cross.transpose();
}

Eigen::Matrix2d EkfSlam::relative_calibration_cov(std::uint16_t id) const {
  const Eigen::Index j = offset_of(id);
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  for (int k = 0; k < 2; ++k)
    if (const Eigen::Index i = calibration_index_[k]; i >= 0) c.col(k) = P_.block<2, 1>(j, i) - P_.block<2, 1>(0, i);
  return c;
}

Eigen::Matrix2d EkfSlam::calibration_cov() const {
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      if (calibration_index_[a] >= 0 && calibration_index_[b] >= 0) c(a, b) = P_(calibration_index_[a], calibration_index_[b]);
  return c;
}

}  // namespace smartobj::core::slam
