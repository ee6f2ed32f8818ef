#include "core/slam/packet_likelihood.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/slam/exp_or_zero.hpp"

namespace smartobj::core::slam {
namespace {

// libm's, one value at a time: glibc picks an FMA version at run time, faster than Eigen's SSE2 packets
// (measured: exp 3.6 against 4.5 ns, log 2.4 against 4.6 ns a value).
double exp_of(double v) { return exp_or_zero(v); }
double log_of(double v) { return std::log(v); }

}  // namespace

template <class F>
void PacketLikelihood::for_each_block(const double* xs, const double* ys, std::size_t n, F&& f) {
  Block x, y;
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t count = std::min(kBlock, n - first);
    for (std::size_t i = 0; i < kBlock; ++i) {
      const std::size_t k = first + std::min(i, count - 1);
      x[static_cast<Eigen::Index>(i)] = xs[k];
      y[static_cast<Eigen::Index>(i)] = ys[k];
    }
    f(first, count, x, y);
  }
}

PacketLikelihood::BlockResiduals PacketLikelihood::block_residuals(const Block& x, const Block& y) const {
  const PacketTerms& p = packet_;
  const ranging::PathLossModel& pl = *model_.path_loss;
  const Block dx = x - p.robot_xy.x(), dy = y - p.robot_xy.y();
  const Block rho = (dx * dx + dy * dy).sqrt().max(kMinRhoM);
  const Block ux = dx / rho, uy = dy / rho;
  const Block proj = (ux * ux * p.robot_xy_cov(0, 0) + 2.0 * ux * uy * p.robot_xy_cov(0, 1) +
                      uy * uy * p.robot_xy_cov(1, 1)).max(0.0);
  BlockResiduals r;
  const bool range = model_.domain == MeasurementDomain::kRange;
  Block expected;
  if (range) {
    // The noise of eq. (1)'s range grows with the true distance, so the likelihood takes the table's sigma at
    // the place's distance (sigma at the measured range would let every loud packet pull the cloud in).
    for (Eigen::Index i = 0; i < rho.size(); ++i) {
      const double s = model_.table->sigma_at(rho[i]);
      r.var[i] = s * s * p.noise_variance_scale;
    }
    r.pose_var = proj;
    expected = rho;
  } else {
    // eq. (1) and its slope, PathLossModel's own (inline), one place at a time: a libm log10 each.
    const Block slope = rho.unaryExpr([&](double d) { return pl.dbm_slope_per_m(d); });
    r.pose_var = slope * slope * proj;
    r.var = Block::Constant(p.var_z);
    expected = rho.unaryExpr([&](double d) { return pl.expected_dbm(d); });
  }
  r.e = p.z - expected;
  if (model_.walls != nullptr && !model_.walls->empty()) {
    Block loss;
    model_.walls->loss_db(p.robot_xy, x.data(), y.data(), kBlock, loss.data());
    for (Eigen::Index i = 0; i < loss.size(); ++i) {
      if (!(loss[i] > 0.0)) continue;
      // Range domain: the loss is given back to the packet before eq. (1) is inverted.
      r.e[i] = range ? pl.range_from_dbm(p.rssi_dbm + loss[i]) - rho[i] : p.z - (expected[i] - loss[i]);
    }
  }
  r.var += r.pose_var;
  return r;
}

void PacketLikelihood::residuals(const double* xs, const double* ys, std::size_t n, double* e, double* var,
                                 double* pose_var) const {
  for_each_block(xs, ys, n, [&](std::size_t first, std::size_t count, const Block& x, const Block& y) {
    const BlockResiduals r = block_residuals(x, y);
    for (std::size_t i = 0; i < count; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      if (e) e[first + i] = r.e[j];
      if (var) var[first + i] = r.var[j];
      if (pose_var) pose_var[first + i] = r.pose_var[j];
    }
  });
}

void PacketLikelihood::log_likelihoods(const double* xs, const double* ys, std::size_t n, double* out) const {
  const double inlier_share = 1.0 - model_.outlier_probability;
  const double two_pi = 2.0 * std::numbers::pi;
  for_each_block(xs, ys, n, [&](std::size_t first, std::size_t count, const Block& x, const Block& y) {
    const BlockResiduals r = block_residuals(x, y);
    const Block gauss = (-0.5 * r.e * r.e / r.var).unaryExpr(&exp_of) / (two_pi * r.var).sqrt();
    const Block ll = (inlier_share * gauss + model_.floor_density).unaryExpr(&log_of);
    for (std::size_t i = 0; i < count; ++i) out[first + i] = ll[static_cast<Eigen::Index>(i)];
  });
}

void PacketLikelihood::tracked_log_likelihoods(const double* xs, const double* ys, std::size_t n,
                                               const ShadowingVariance& shadow, double* mu, double* out) const {
  const double inlier_share = 1.0 - model_.outlier_probability;
  const double two_pi = 2.0 * std::numbers::pi;
  for_each_block(xs, ys, n, [&](std::size_t first, std::size_t count, const Block& x, const Block& y) {
    const BlockResiduals r = block_residuals(x, y);
    Block m;
    for (std::size_t i = 0; i < kBlock; ++i) m[static_cast<Eigen::Index>(i)] = mu[first + std::min(i, count - 1)];
    const Block innovation = r.e - m;
    const Block s_var = shadow.innovation_variance() + r.pose_var;
    const Block inlier =
        inlier_share * (-0.5 * innovation * innovation / s_var).unaryExpr(&exp_of) / (two_pi * s_var).sqrt();
    const Block total = inlier + model_.floor_density;
    // An outlier says nothing about the shadowing: the mean moves by the packet's chance of being an inlier.
    const Block moved = m + inlier / total * shadow.variance() / s_var * innovation;
    const Block ll = total.unaryExpr(&log_of);
    for (std::size_t i = 0; i < count; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      mu[first + i] = moved[j];
      out[first + i] = ll[j];
    }
  });
}

}  // namespace smartobj::core::slam
