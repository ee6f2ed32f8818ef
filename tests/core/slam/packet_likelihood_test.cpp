#include "core/slam/packet_likelihood.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace smartobj::core::slam {
namespace {

struct LinkSetup {
  ranging::PathLossModel path_loss;
  ranging::CalibrationTable table = ranging::CalibrationTable::analytic(path_loss, 4.0);
  ranging::WallLossModel walls{{{{4, 0}, {4, 8}, 4.0}, {{4, 5}, {10, 5}, 12.0}}};
  LikelihoodModel model(MeasurementDomain domain) const {
    LikelihoodModel m;
    m.domain = domain;
    m.path_loss = &path_loss;
    m.table = &table;
    m.walls = &walls;
    m.outlier_probability = 0.05;
    m.floor_density = 1e-3;
    return m;
  }
  PacketTerms packet(MeasurementDomain domain) const {
    PacketTerms p;
    p.robot_xy = {1.5, 2.0};
    p.robot_xy_cov << 0.04, 0.01, 0.01, 0.09;
    p.rssi_dbm = -62.0;
    p.z = domain == MeasurementDomain::kDb ? p.rssi_dbm : path_loss.range_from_dbm(p.rssi_dbm);
    p.var_z = 16.0;
    p.noise_variance_scale = 1.5;
    return p;
  }
};

// The model of ring_particle_filter.hpp, one place at a time, written out directly.
struct Reference {
  double e, var, pose_var;
};
Reference reference(const LinkSetup& s, MeasurementDomain domain, const PacketTerms& p, double x, double y) {
  const Eigen::Vector2d d = Eigen::Vector2d(x, y) - p.robot_xy;
  const double rho = std::max(d.norm(), PacketLikelihood::kMinRhoM);
  const Eigen::Vector2d u = d / rho;
  const double proj = std::max(0.0, u.dot(p.robot_xy_cov * u));
  const double loss = s.walls.loss_db(p.robot_xy, {x, y});
  if (domain == MeasurementDomain::kRange) {
    const double sr = s.table.sigma_at(rho);
    const double e = loss > 0.0 ? s.path_loss.range_from_dbm(p.rssi_dbm + loss) - rho : p.z - rho;
    return {e, sr * sr * p.noise_variance_scale + proj, proj};
  }
  const double slope = s.path_loss.dbm_slope_per_m(rho);
  const double e = p.z - (s.path_loss.expected_dbm(rho) - loss);
  return {e, p.var_z + slope * slope * proj, slope * slope * proj};
}

std::vector<Eigen::Vector2d> places(int n) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<Eigen::Vector2d> out{{1.5, 2.0}, {1.51, 2.0}, {4.0, 3.0}};  // on the robot, next to it, on a wall
  while (static_cast<int>(out.size()) < n) out.emplace_back(u(gen), u(gen));
  return out;
}

class PacketLikelihoodTest : public ::testing::TestWithParam<MeasurementDomain> {};

TEST_P(PacketLikelihoodTest, MatchesTheModelWrittenOut) {
  const LinkSetup s;
  const MeasurementDomain domain = GetParam();
  const PacketTerms p = s.packet(domain);
  const PacketLikelihood l(s.model(domain), p);
  const auto pts = places(300);
  std::vector<double> xs, ys;
  for (const auto& q : pts) {
    xs.push_back(q.x());
    ys.push_back(q.y());
  }
  std::vector<double> e(pts.size()), var(pts.size()), pose_var(pts.size()), ll(pts.size());
  l.residuals(xs.data(), ys.data(), pts.size(), e.data(), var.data(), pose_var.data());
  l.log_likelihoods(xs.data(), ys.data(), pts.size(), ll.data());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Reference r = reference(s, domain, p, xs[i], ys[i]);
    EXPECT_NEAR(e[i], r.e, 1e-9 * (1.0 + std::abs(r.e))) << "place " << i;
    EXPECT_NEAR(var[i], r.var, 1e-9 * r.var) << "place " << i;
    EXPECT_NEAR(pose_var[i], r.pose_var, 1e-9 * (1e-12 + r.pose_var)) << "place " << i;
    const double gauss = std::exp(-0.5 * r.e * r.e / r.var) / std::sqrt(2.0 * std::numbers::pi * r.var);
    EXPECT_NEAR(ll[i], std::log(0.95 * gauss + 1e-3), 1e-9) << "place " << i;
  }
}

TEST_P(PacketLikelihoodTest, TrackedShadowingMovesTheMeanByTheInlierChance) {
  const LinkSetup s;
  const MeasurementDomain domain = GetParam();
  const PacketTerms p = s.packet(domain);
  const PacketLikelihood l(s.model(domain), p);
  ShadowingVariance shadow(6.0, 2.0);
  const auto pts = places(100);
  std::vector<double> xs, ys, mu, ll(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    xs.push_back(pts[i].x());
    ys.push_back(pts[i].y());
    mu.push_back(0.1 * static_cast<double>(i % 7) - 0.3);
  }
  const std::vector<double> mu_before = mu;
  l.tracked_log_likelihoods(xs.data(), ys.data(), pts.size(), shadow, mu.data(), ll.data());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Reference r = reference(s, domain, p, xs[i], ys[i]);
    const double innovation = r.e - mu_before[i];
    const double s_var = shadow.innovation_variance() + r.pose_var;
    const double inlier = 0.95 * std::exp(-0.5 * innovation * innovation / s_var) / std::sqrt(2.0 * std::numbers::pi * s_var);
    EXPECT_NEAR(ll[i], std::log(inlier + 1e-3), 1e-9) << "place " << i;
    const double moved = mu_before[i] + inlier / (inlier + 1e-3) * shadow.variance() / s_var * innovation;
    EXPECT_NEAR(mu[i], moved, 1e-9 * (1.0 + std::abs(moved))) << "place " << i;
  }
}

TEST_P(PacketLikelihoodTest, APlaceHasTheSameValueWhereverItIsAsked) {
  // The filters' results must be a function of the places, not of how many were asked for together or in
  // which order (the blocks are padded): every place alone, and in batches of every size around the block's.
  const LinkSetup s;
  const MeasurementDomain domain = GetParam();
  const PacketLikelihood l(s.model(domain), s.packet(domain));
  const auto pts = places(3 * static_cast<int>(PacketLikelihood::kBlock) + 5);
  std::vector<double> xs, ys;
  for (const auto& q : pts) {
    xs.push_back(q.x());
    ys.push_back(q.y());
  }
  std::vector<double> all(pts.size());
  l.log_likelihoods(xs.data(), ys.data(), pts.size(), all.data());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    double one = 0.0;
    l.log_likelihoods(&xs[i], &ys[i], 1, &one);
    ASSERT_EQ(one, all[i]) << "place " << i;
  }
  for (std::size_t n : {PacketLikelihood::kBlock - 1, PacketLikelihood::kBlock, PacketLikelihood::kBlock + 1}) {
    std::vector<double> part(n);
    l.log_likelihoods(xs.data() + 7, ys.data() + 7, n, part.data());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(part[i], all[i + 7]) << "batch of " << n << ", place " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(BothDomains, PacketLikelihoodTest,
                         ::testing::Values(MeasurementDomain::kRange, MeasurementDomain::kDb),
                         [](const auto& info) { return info.param == MeasurementDomain::kRange ? "range" : "db"; });

}  // namespace
}  // namespace smartobj::core::slam
